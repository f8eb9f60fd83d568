package org.ardusim.experiment.output;

import java.util.List;

/**
 * Per-UAV figures computed from its path samples (pure; see docs/results.md).
 *
 * <ul>
 * <li>{@code flightTimeS}: time airborne, summing every interval between consecutive samples of which at least one
 * end is airborne; airborne means more than {@value #AIRBORNE_HEIGHT_M} m above the ground: the z of the UAV's home
 * when the runner knows it, else the lower of its first and last samples (a UAV may take off in a protocol's setup
 * step, before the test and its path begin, and land at the end).</li>
 * <li>{@code distanceM}: 3-D length of the sampled path (x, y, z); {@code horizontalDistanceM} the same in x, y.</li>
 * <li>{@code maxSpeedMps}: the highest reported ground speed; samples without one ({@code NaN}) count with the
 * speed derived from the positions around them.</li>
 * <li>{@code maxHeightM}: the highest z above the ground.</li>
 * </ul>
 *
 * @param samples              number of samples
 * @param durationS            time from first to last sample
 */
public record FlightStatistics(int samples, double durationS, double flightTimeS, double distanceM,
        double horizontalDistanceM, double maxSpeedMps, double maxHeightM) {

    /** Height above the ground from which a UAV counts as airborne, metres. */
    public static final double AIRBORNE_HEIGHT_M = 0.5;

    /** Every figure zero. */
    public static final FlightStatistics EMPTY = new FlightStatistics(0, 0, 0, 0, 0, 0, 0);

    /**
     * The figures of one UAV's samples, in time order (an out-of-order sample is a bug and throws), the ground taken
     * as the lower of the first and last samples.
     */
    public static FlightStatistics of(List<PathSample> path) {
        if (path.isEmpty()) {
            return EMPTY;
        }
        return of(path, Math.min(path.get(0).zM(), path.get(path.size() - 1).zM()));
    }

    /** The figures of one UAV's samples, in time order, with its ground at {@code groundZM} (z of its home). */
    public static FlightStatistics of(List<PathSample> path, double groundZM) {
        if (path.isEmpty()) {
            return EMPTY;
        }
        PathSample first = path.get(0);
        double ground = groundZM;
        double flight = 0;
        double distance = 0;
        double horizontal = 0;
        double maxSpeed = Double.isNaN(first.speedMps()) ? 0 : first.speedMps();
        double maxHeight = Math.max(0, first.zM() - ground);
        PathSample prev = first;
        for (int i = 1; i < path.size(); i++) {
            PathSample s = path.get(i);
            double dt = s.timeS() - prev.timeS();
            if (dt < 0) {
                throw new IllegalArgumentException("path samples out of time order: " + prev.timeS() + " s then "
                        + s.timeS() + " s");
            }
            double dx = s.xM() - prev.xM();
            double dy = s.yM() - prev.yM();
            double dz = s.zM() - prev.zM();
            double h = Math.hypot(dx, dy);
            horizontal += h;
            distance += Math.sqrt(h * h + dz * dz);
            if (airborne(prev, ground) || airborne(s, ground)) {
                flight += dt;
            }
            double speed = s.speedMps();
            if (Double.isNaN(speed)) {
                speed = dt > 0 ? h / dt : 0;
            }
            maxSpeed = Math.max(maxSpeed, speed);
            maxHeight = Math.max(maxHeight, s.zM() - ground);
            prev = s;
        }
        return new FlightStatistics(path.size(), prev.timeS() - first.timeS(), flight, distance, horizontal,
                maxSpeed, maxHeight);
    }

    private static boolean airborne(PathSample s, double groundZ) {
        return s.zM() - groundZ > AIRBORNE_HEIGHT_M;
    }
}
