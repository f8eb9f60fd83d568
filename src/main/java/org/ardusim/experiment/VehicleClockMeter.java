package org.ardusim.experiment;

import java.util.Locale;
import org.ardusim.copter.CopterListener;

/**
 * How fast each vehicle's own clock runs against the wall clock, measured from its heartbeats: ArduPilot (SITL and
 * the embedded vehicle alike) sends one HEARTBEAT per second of its own time, so n heartbeats received over a wall
 * span t say the vehicle ran (n − 1)/t times faster than real time. This is how a run checks that the vehicles kept
 * up with {@code --speedup} (on a loaded machine they fall behind, and the experiment clock follows them). A
 * {@link CopterListener} on every Controller ({@link #onHeartbeat} runs on the link loop: it only stamps the
 * heartbeat with the wall clock); counts from {@link #start()} (the start of the test), read after the test.
 */
final class VehicleClockMeter implements CopterListener {
    private boolean started;
    private final long[] first;
    private final long[] last;
    private final int[] count;

    VehicleClockMeter(int uavs) {
        first = new long[uavs];
        last = new long[uavs];
        count = new int[uavs];
    }

    /** Counts the heartbeats from now on. */
    synchronized void start() {
        started = true;
    }

    @Override
    public synchronized void onHeartbeat(int uavId) {
        if (!started || uavId < 0 || uavId >= count.length) {
            return;
        }
        long now = System.nanoTime();
        if (count[uavId]++ == 0) {
            first[uavId] = now;
        }
        last[uavId] = now;
    }

    /** UAV i's measured speed-up (vehicle seconds per wall second), NaN with fewer than 3 heartbeats. */
    synchronized double speedup(int i) {
        return count[i] < 3 || last[i] == first[i] ? Double.NaN : (count[i] - 1) / ((last[i] - first[i]) / 1e9);
    }

    /** {@code vehicle clocks: 4.9× mean, 4.7× slowest (UAV 3), asked 5×}; null when nothing was measured. */
    String summary(double asked) {
        double sum = 0;
        int n = 0;
        double min = Double.POSITIVE_INFINITY;
        int slowest = -1;
        for (int i = 0; i < count.length; i++) {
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
        return String.format(Locale.ROOT, "vehicle clocks (from heartbeats): %.2f× mean, %.2f× slowest (UAV %d), "
                + "asked %s×", sum / n, min, slowest, asked == Math.rint(asked) ? String.valueOf((long) asked)
                : String.valueOf(asked));
    }

    /** The slowest measured speed-up, NaN when nothing was measured. */
    double slowest() {
        double min = Double.NaN;
        for (int i = 0; i < count.length; i++) {
            double s = speedup(i);
            if (!Double.isNaN(s) && (Double.isNaN(min) || s < min)) {
                min = s;
            }
        }
        return min;
    }
}
