package org.ardusim.experiment;

import java.util.List;
import java.util.Locale;

/**
 * While the runner waits for every UAV to say it is ready to arm (state STARTING_UAVS): how many are, and for
 * how long it has waited. Published about once a second and once more when the wait ends.
 *
 * @param ready     UAVs ready to arm (and whose home is known)
 * @param total     UAVs in the experiment
 * @param waitedS   seconds of experiment time since the wait began
 * @param notReady  the UAVs not ready yet, each with why ({@code UAV 3: GPS fix 1: PreArm: Need Position
 *                  Estimate}), in id order; at most {@link #MAX_LISTED}
 */
public record ReadinessProgress(int ready, int total, double waitedS, List<String> notReady) {
    /** How many not-ready UAVs a progress carries. */
    public static final int MAX_LISTED = 10;

    public ReadinessProgress {
        notReady = List.copyOf(notReady);
    }

    /** {@code waiting for UAVs ready to arm: 7/10, 31 s}. */
    public String statusLine() {
        return String.format(Locale.ROOT, "waiting for UAVs ready to arm: %d/%d, %.0f s", ready, total, waitedS);
    }
}
