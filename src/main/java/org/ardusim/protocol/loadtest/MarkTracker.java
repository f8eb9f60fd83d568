package org.ardusim.protocol.loadtest;

import java.time.Duration;
import java.util.Arrays;
import java.util.concurrent.CompletableFuture;
import org.ardusim.protocol.Clock;

/**
 * The marks one UAV has passed: fed with (distance along the path, experiment time) samples, it interpolates the
 * instant each mark was crossed, in seconds from the UAV's start. Fed by one observer thread; read after
 * {@link #passedAll}.
 */
final class MarkTracker {
    private final double[] marksM;
    private final double[] timesS;
    private final long startNanos;
    private final CompletableFuture<Void> done = new CompletableFuture<>();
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
            done.complete(null);
        }
    }

    boolean passedAll() {
        return done.isDone();
    }

    /** Waits at most {@code timeout} of experiment time for every mark; whether every one was passed. */
    boolean awaitAll(Clock clock, Duration timeout) throws InterruptedException {
        return clock.await(done, timeout) && passedAll();
    }

    /** Seconds from the start to each mark, NaN for marks not passed (a copy). */
    synchronized double[] timesS() {
        return timesS.clone();
    }
}
