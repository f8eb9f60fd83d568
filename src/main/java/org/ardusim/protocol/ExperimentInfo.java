package org.ardusim.protocol;

import java.util.List;
import java.util.Optional;
import org.ardusim.mission.Mission;
import org.ardusim.mission.MissionOptions;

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
 */
public record ExperimentInfo(int uavCount, double originLatDeg, double originLonDeg, List<Mission> missions,
        MissionOptions missionOptions, long seed, double speedup) {
    public ExperimentInfo {
        if (uavCount < 1) {
            throw new IllegalArgumentException("uavCount must be ≥ 1, got " + uavCount);
        }
        missions = List.copyOf(missions);
        java.util.Objects.requireNonNull(missionOptions, "missionOptions");
    }

    /** UAV {@code uavId}'s mission, if the experiment has missions. */
    public Optional<Mission> mission(int uavId) {
        return uavId < missions.size() ? Optional.of(missions.get(uavId)) : Optional.empty();
    }
}
