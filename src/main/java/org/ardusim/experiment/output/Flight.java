package org.ardusim.experiment.output;

import java.util.List;

/**
 * One UAV's path thinned for pictures: at most a given number of its samples, evenly spaced in sample order, the
 * first and the last always kept, as primitive arrays (a thousand UAVs' flights fit in tens of megabytes).
 *
 * @param uav            the UAV id
 * @param timeS          experiment time of each kept sample
 * @param eastM          local east
 * @param northM         local north
 * @param upM            height above the experiment origin
 * @param speedMps       ground speed ({@code NaN} when unknown)
 * @param lastHeadingDeg heading at the last sample
 */
public record Flight(int uav, double[] timeS, double[] eastM, double[] northM, double[] upM, double[] speedMps,
        double lastHeadingDeg) {

    /** Kept samples. */
    public int size() {
        return timeS.length;
    }

    /** The flight of {@code path}, thinned to at most {@code maxPoints} samples (≥ 2). */
    public static Flight of(int uav, List<PathSample> path, int maxPoints) {
        int n = path.size();
        int keep = n <= maxPoints ? n : Math.max(2, maxPoints);
        double[] t = new double[keep];
        double[] e = new double[keep];
        double[] no = new double[keep];
        double[] z = new double[keep];
        double[] v = new double[keep];
        for (int k = 0; k < keep; k++) {
            int i = keep == n ? k : (int) Math.round(k * (n - 1) / (double) (keep - 1));
            PathSample s = path.get(i);
            t[k] = s.timeS();
            e[k] = s.xM();
            no[k] = s.yM();
            z[k] = s.zM();
            v[k] = s.speedMps();
        }
        double heading = n == 0 ? 0 : path.get(n - 1).headingDeg();
        return new Flight(uav, t, e, no, z, v, Double.isFinite(heading) ? heading : 0);
    }

    /** How many samples each of {@code uavs} flights keeps: 2000, fewer beyond 500 UAVs (a million in all). */
    public static int pointsPerUav(int uavs) {
        return Math.max(200, Math.min(2000, 1_000_000 / Math.max(1, uavs)));
    }
}
