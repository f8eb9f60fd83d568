package org.ardusim.protocol;

import java.util.List;
import java.util.Optional;
import org.ardusim.mission.Mission;
import org.ardusim.mission.MissionOptions;
import org.ardusim.mission.geo.GeoPoint;

/**
 * What a protocol learns about the whole experiment before it starts (for {@link Protocol#startPositions} and
 * {@link Protocol#initialize}).
 *
 * @param uavCount     number of UAVs (ids 0..uavCount-1)
 * @param originLatDeg experiment origin: local x/y are metres east/north of it
 * @param originLonDeg experiment origin longitude
 * @param missions     one planned mission per UAV, in id order, or empty when the experiment has none
 * @param missionOptions how missions are flown ({@code missions.*} of the configuration)
 * @param seed         the root random seed ({@code simulation.seed}); derive streams from it, never from the time
 * @param speedup      simulated seconds per wall second
 * @param ground       where each UAV stands before take-off, in id order, when the runner knows it rather than the
 *                     protocol: on real UAVs, the positions the PC companion saw when it sent the setup command.
 *                     Empty in the simulator, where the protocol's {@link Protocol#startPositions} (or the
 *                     missions' first points) place the UAVs.
 */
public record ExperimentInfo(int uavCount, double originLatDeg, double originLonDeg, List<Mission> missions,
        MissionOptions missionOptions, long seed, double speedup, List<GeoPoint> ground) {
    public ExperimentInfo {
        if (uavCount < 1) {
            throw new IllegalArgumentException("uavCount must be ≥ 1, got " + uavCount);
        }
        missions = List.copyOf(missions);
        java.util.Objects.requireNonNull(missionOptions, "missionOptions");
        ground = List.copyOf(ground);
        if (!ground.isEmpty() && ground.size() != uavCount) {
            throw new IllegalArgumentException("ground: " + ground.size() + " positions for " + uavCount + " UAVs");
        }
    }

    /** The simulator's form: the protocol or the missions place the UAVs ({@link #ground} empty). */
    public ExperimentInfo(int uavCount, double originLatDeg, double originLonDeg, List<Mission> missions,
            MissionOptions missionOptions, long seed, double speedup) {
        this(uavCount, originLatDeg, originLonDeg, missions, missionOptions, seed, speedup, List.of());
    }

    /** UAV {@code uavId}'s mission, if the experiment has missions. */
    public Optional<Mission> mission(int uavId) {
        return uavId < missions.size() ? Optional.of(missions.get(uavId)) : Optional.empty();
    }
}
