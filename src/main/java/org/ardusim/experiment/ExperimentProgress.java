package org.ardusim.experiment;

/**
 * What the one-line progress status shows (CLI) and the GUI status line: published by the runner about once a
 * second.
 *
 * @param state       the lifecycle state
 * @param elapsedS    simulated seconds since the test started (0 before)
 * @param uavsFlying  UAVs in the air
 * @param uavCount    UAVs in the experiment
 * @param collisions  collisions detected so far
 */
public record ExperimentProgress(ExperimentState state, double elapsedS, int uavsFlying, int uavCount,
        long collisions) {

    /** {@code TEST_IN_PROGRESS  t=125 s  flying 9/10  collisions 0}. */
    public String statusLine() {
        return String.format(java.util.Locale.ROOT, "%s  t=%.0f s  flying %d/%d  collisions %d", state, elapsedS,
                uavsFlying, uavCount, collisions);
    }
}
