package org.ardusim.experiment;

import java.util.Locale;
import org.ardusim.copter.CopterListener;

/**
 * How fast each vehicle's own clock runs against the wall clock, measured from the {@code time_boot_ms} of its
 * GLOBAL_POSITION_INT ({@link CopterListener#onVehicleTime}, 5 Hz): vehicle milliseconds elapsed over wall
 * milliseconds elapsed between the first and the last message since {@link #start()} (the start of the test). This
 * is how a run checks that the vehicles kept up with {@code --speedup} (on a loaded machine they fall behind, and the
 * experiment clock follows them). Counting heartbeats instead would read a little fast: ArduPilot sends one per
 * second of its own time and one more at each mode change. A vehicle whose clock goes back (it rebooted) starts a new
 * span; the spans add up. {@link #onVehicleTime} runs on the link loop: it only stamps the message with the wall
 * clock; read after the test.
 */
final class VehicleClockMeter implements CopterListener {
    /** Less wall time than this measured for a UAV: no figure for it. */
    private static final long MIN_SPAN_NANOS = 1_000_000_000L;
    private boolean started;
    private final long[] firstWall;
    private final long[] lastWall;
    private final long[] firstBoot;
    private final long[] lastBoot;
    private final boolean[] seen;
    /** Vehicle milliseconds and wall nanoseconds of the spans closed by a reboot. */
    private final long[] doneBootMs;
    private final long[] doneWallNanos;

    VehicleClockMeter(int uavs) {
        firstWall = new long[uavs];
        lastWall = new long[uavs];
        firstBoot = new long[uavs];
        lastBoot = new long[uavs];
        seen = new boolean[uavs];
        doneBootMs = new long[uavs];
        doneWallNanos = new long[uavs];
    }

    /** Measures from now on. */
    synchronized void start() {
        started = true;
    }

    @Override
    public void onVehicleTime(int uavId, long timeBootMs) {
        sample(uavId, timeBootMs, System.nanoTime());
    }

    /** One message of UAV {@code uavId}: its vehicle time, and the wall time it arrived at. */
    synchronized void sample(int uavId, long timeBootMs, long wallNanos) {
        if (!started || uavId < 0 || uavId >= seen.length) {
            return;
        }
        if (!seen[uavId] || timeBootMs < lastBoot[uavId]) {
            if (seen[uavId]) {   // rebooted: close the span so far
                doneBootMs[uavId] += lastBoot[uavId] - firstBoot[uavId];
                doneWallNanos[uavId] += lastWall[uavId] - firstWall[uavId];
            }
            seen[uavId] = true;
            firstBoot[uavId] = timeBootMs;
            firstWall[uavId] = wallNanos;
        }
        lastBoot[uavId] = timeBootMs;
        lastWall[uavId] = wallNanos;
    }

    /** UAV i's measured speed-up (vehicle seconds per wall second), NaN over less than a second of wall time. */
    synchronized double speedup(int i) {
        if (!seen[i]) {
            return Double.NaN;
        }
        long wallNanos = doneWallNanos[i] + lastWall[i] - firstWall[i];
        long bootMs = doneBootMs[i] + lastBoot[i] - firstBoot[i];
        return wallNanos < MIN_SPAN_NANOS ? Double.NaN : bootMs * 1e6 / wallNanos;
    }

    /**
     * {@code vehicle clocks (from time_boot_ms): 4.90× mean, 4.70× slowest (UAV 3), asked 5×}; null when nothing was
     * measured.
     */
    String summary(double asked) {
        double sum = 0;
        int n = 0;
        double min = Double.POSITIVE_INFINITY;
        int slowest = -1;
        for (int i = 0; i < seen.length; i++) {
            double s = speedup(i);
            if (!Double.isNaN(s)) {
                sum += s;
                n++;
                if (s < min) {
                    min = s;
                    slowest = i;
                }
            }
        }
        if (n == 0) {
            return null;
        }
        return String.format(Locale.ROOT, "vehicle clocks (from time_boot_ms): %.2f× mean, %.2f× slowest (UAV %d), "
                + "asked %s×", sum / n, min, slowest, asked == Math.rint(asked) ? String.valueOf((long) asked)
                : String.valueOf(asked));
    }

    /** The slowest measured speed-up, NaN when nothing was measured. */
    double slowest() {
        double min = Double.NaN;
        for (int i = 0; i < seen.length; i++) {
            double s = speedup(i);
            if (!Double.isNaN(s) && (Double.isNaN(min) || s < min)) {
                min = s;
            }
        }
        return min;
    }
}
