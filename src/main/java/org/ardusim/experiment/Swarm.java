package org.ardusim.experiment;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;

/**
 * The swarm a real UAV flies in, as the PC companion saw it when it sent the setup command: every UAV it heard,
 * sorted by id, with where each one stood. A UAV's protocol sees the swarm as the simulator's experiment: the
 * member at index {@code i} is the protocol's UAV {@code i} (so the lowest id is the protocol's UAV 0, e.g.
 * follow-me's master), {@link #size()} is {@code uavCount}.
 *
 * @param members the UAVs, sorted by id, ids distinct
 */
public record Swarm(List<Member> members) {

    /** One UAV of the swarm: its real id and its position (WGS84 degrees) when the setup command was sent. */
    public record Member(int id, double latDeg, double lonDeg) {
    }

    public Swarm {
        List<Member> sorted = new ArrayList<>(members);
        sorted.sort(Comparator.comparingInt(Member::id));
        for (int i = 1; i < sorted.size(); i++) {
            if (sorted.get(i).id() == sorted.get(i - 1).id()) {
                throw new IllegalArgumentException("UAV id " + sorted.get(i).id() + " twice in the swarm");
            }
        }
        if (sorted.isEmpty()) {
            throw new IllegalArgumentException("a swarm has at least one UAV");
        }
        members = List.copyOf(sorted);
    }

    /** A swarm of one: the UAV alone ({@code --start-now}, no companion); its position unknown (NaN). */
    public static Swarm alone(int id) {
        return new Swarm(List.of(new Member(id, Double.NaN, Double.NaN)));
    }

    public int size() {
        return members.size();
    }

    /** The protocol's index of UAV {@code id}, or -1 when it is not a member. */
    public int indexOf(int id) {
        for (int i = 0; i < members.size(); i++) {
            if (members.get(i).id() == id) {
                return i;
            }
        }
        return -1;
    }

    /** Whether every member's position is known. */
    public boolean positionsKnown() {
        return members.stream().allMatch(m -> !Double.isNaN(m.latDeg()) && !Double.isNaN(m.lonDeg()));
    }
}
