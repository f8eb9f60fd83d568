package org.ardusim.experiment.output;

import java.util.List;
import java.util.Optional;

/**
 * One UAV's line of the summary.
 *
 * @param uav                 the UAV id
 * @param flight              figures from its path
 * @param batteryUsedPercent  battery used during the run, percent of capacity ({@code NaN} when unknown)
 * @param loss                its link's first loss during the run, if it was lost
 */
public record UavResult(int uav, FlightStatistics flight, double batteryUsedPercent, Optional<UavLoss> loss) {
    /** The result of a UAV from its path samples and the battery it used ({@code NaN} when unknown). */
    public static UavResult of(int uav, List<PathSample> path, double batteryUsedPercent) {
        return new UavResult(uav, FlightStatistics.of(path), batteryUsedPercent, Optional.empty());
    }

    /** The same, with the z of the UAV's home as its ground ({@link FlightStatistics#of(List, double)}). */
    public static UavResult of(int uav, List<PathSample> path, double batteryUsedPercent, double groundZM) {
        return new UavResult(uav, FlightStatistics.of(path, groundZM), batteryUsedPercent, Optional.empty());
    }

    /** The same result with its link's loss. */
    public UavResult withLoss(Optional<UavLoss> l) {
        return new UavResult(uav, flight, batteryUsedPercent, l);
    }
}
