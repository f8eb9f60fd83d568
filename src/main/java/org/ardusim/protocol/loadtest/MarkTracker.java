package org.ardusim.protocol.loadtest;

import java.util.Arrays;
import java.util.concurrent.CountDownLatch;

/**
 * The marks one UAV has passed: fed with (distance along the path, experiment time) samples, it interpolates the
 * instant each mark was crossed, in seconds from the UAV's start. Fed by one observer thread; read after
 * {@link #passedAll}.
 */
final class MarkTracker {
    private final double[] marksM;
    private final double[] timesS;
    private final long startNanos;
    private final CountDownLatch done = new CountDownLatch(1);
    private int next;
    private double lastAlongM = Double.NaN;
    private long lastNanos;
    private long lastPositionNanos;

    private final double zeroM;

    /** {@code zeroM}: the distance along the path of the UAV's start, subtracted from every sample. */
    MarkTracker(double[] marksM, long startNanos, double zeroM) {
        this.zeroM = zeroM;
        this.marksM = marksM;
        this.startNanos = startNanos;
        this.timesS = new double[marksM.length];
        Arrays.fill(timesS, Double.NaN);
    }

    /**
     * A position sample: {@code positionNanos} identifies it (the same sample twice is ignored), {@code alongM} is
     * the distance along the path and {@code nowNanos} the experiment time it was seen at.
     */
    synchronized void sample(long positionNanos, double alongM, long nowNanos) {
        if (positionNanos == lastPositionNanos || Double.isNaN(alongM)) {
            return;
        }
        lastPositionNanos = positionNanos;
        alongM -= zeroM;
        if (!Double.isNaN(lastAlongM)) {
            while (next < marksM.length && alongM >= marksM[next] && alongM > lastAlongM) {
                double f = (marksM[next] - lastAlongM) / (alongM - lastAlongM);
                f = Math.max(0, Math.min(1, f));
                double t = lastNanos + f * (nowNanos - lastNanos);
                timesS[next] = (t - startNanos) / 1e9;
                next++;
            }
        }
        lastAlongM = alongM;
        lastNanos = nowNanos;
        if (next == marksM.length) {
            done.countDown();
        }
    }

    boolean passedAll() {
        return done.getCount() == 0;
    }

    /** Waits at most {@code wallNanos} of wall time for every mark. */
    void awaitAll(long wallNanos) throws InterruptedException {
        done.await(wallNanos, java.util.concurrent.TimeUnit.NANOSECONDS);
    }

    /** Seconds from the start to each mark, NaN for marks not passed (a copy). */
    synchronized double[] timesS() {
        return timesS.clone();
    }
}
