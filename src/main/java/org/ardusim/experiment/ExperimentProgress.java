package org.ardusim.experiment;

import java.util.Locale;

/**
 * What the one-line progress status shows (CLI) and the GUI status line: published by the runner about once a
 * second while the test runs.
 *
 * @param state            the lifecycle state
 * @param elapsedS         simulated seconds since the test started (0 before)
 * @param uavsFlying       UAVs in the air
 * @param uavCount         UAVs in the experiment
 * @param collisions       collisions detected so far
 * @param waypointsReached mission waypoints reached so far, every UAV's together (0 without missions)
 * @param waypointsTotal   mission waypoints of every UAV's mission together (0: the protocol flies no missions)
 * @param etaS             estimated wall-clock seconds until the test ends ({@link MissionProgress}: the missions'
 *                         remaining legs at their speeds, or the time limit when sooner); NaN when unknown
 */
public record ExperimentProgress(ExperimentState state, double elapsedS, int uavsFlying, int uavCount,
        long collisions, int waypointsReached, int waypointsTotal, double etaS) {

    /** A progress without missions and without an estimate of the time left. */
    public ExperimentProgress(ExperimentState state, double elapsedS, int uavsFlying, int uavCount, long collisions) {
        this(state, elapsedS, uavsFlying, uavCount, collisions, 0, 0, Double.NaN);
    }

    /**
     * {@code TEST_IN_PROGRESS  t=125 s  flying 9/10  waypoints 37/60  collisions 0  eta 1 min 05 s}: the
     * waypoints only when the protocol flies missions, the estimate only when there is one.
     */
    public String statusLine() {
        StringBuilder b = new StringBuilder(String.format(Locale.ROOT, "%s  t=%.0f s  flying %d/%d", state, elapsedS,
                uavsFlying, uavCount));
        if (waypointsTotal > 0) {
            b.append(String.format(Locale.ROOT, "  waypoints %d/%d", waypointsReached, waypointsTotal));
        }
        b.append("  collisions ").append(collisions);
        if (Double.isFinite(etaS)) {
            b.append("  eta ").append(duration(etaS));
        }
        return b.toString();
    }

    /**
     * A time left as people read it: {@code 45 s}, {@code 4 min 05 s} (under ten minutes), {@code 14 min},
     * {@code 2 h 05 min}; rounded to the second (to the minute from ten minutes on).
     */
    public static String duration(double seconds) {
        long s = Math.max(0, Math.round(seconds));
        if (s < 60) {
            return s + " s";
        }
        if (s < 600) {
            return String.format(Locale.ROOT, "%d min %02d s", s / 60, s % 60);
        }
        long min = Math.round(s / 60.0);
        if (min < 60) {
            return min + " min";
        }
        return String.format(Locale.ROOT, "%d h %02d min", min / 60, min % 60);
    }
}
