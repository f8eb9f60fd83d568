package org.ardusim.experiment;

import java.time.Duration;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.locks.Condition;
import java.util.concurrent.locks.LockSupport;
import java.util.function.LongSupplier;
import org.ardusim.protocol.Clock;
import org.ardusim.radio.RadioClock;

/**
 * The experiment clock of a simulated run: wall time times a rate that follows the vehicles. It starts at the asked
 * speed-up; {@link ClockPacer} lowers it to the speed the vehicles' own clocks really run at when the machine
 * cannot keep up (ten SITL processes on two cores), and raises it back, never above the asked speed-up — so that
 * protocol sleeps, path times, the radio's airtimes and the vehicles' physics stay on one time. A rate change
 * re-anchors the clock at the current time: it is continuous and monotonic. Serves protocol code ({@link Clock})
 * and the simulated medium ({@link RadioClock}); waits re-check at least every {@link #MAX_PARK} of wall time, so
 * a rate change is followed within it.
 */
final class PacedClock implements Clock, RadioClock {
    /** Longest single park of a wait: how soon a rate change reaches a sleeping thread. */
    static final Duration MAX_PARK = Duration.ofMillis(50);

    private record Anchor(long wallNanos, long simNanos, double rate) {
    }

    private final LongSupplier wall;
    private final AtomicLong latest = new AtomicLong();
    private volatile Anchor anchor;

    /** A clock at {@code rate}× real time, its zero now. */
    PacedClock(double rate) {
        this(rate, System::nanoTime);
    }

    /** The same on the given wall clock (nanoseconds, monotonic), for tests. */
    PacedClock(double rate, LongSupplier wall) {
        checkRate(rate);
        this.wall = wall;
        this.anchor = new Anchor(wall.getAsLong(), 0, rate);
    }

    private static void checkRate(double rate) {
        if (!(rate > 0) || Double.isInfinite(rate)) {
            throw new IllegalArgumentException("clock rate must be > 0, got " + rate);
        }
    }

    @Override
    public long nanoTime() {
        Anchor a = anchor;
        long t = a.simNanos + (long) ((wall.getAsLong() - a.wallNanos) * a.rate);
        return latest.accumulateAndGet(t, Math::max);   // monotonic across a concurrent rate change
    }

    /** The current rate (experiment seconds per wall second). */
    double rate() {
        return anchor.rate;
    }

    /** From now on, {@code rate}× real time, continuing from the current time. */
    synchronized void setRate(double rate) {
        checkRate(rate);
        long w = wall.getAsLong();
        Anchor a = anchor;
        anchor = new Anchor(w, a.simNanos + (long) ((w - a.wallNanos) * a.rate), rate);
    }

    /** Wall nanoseconds that {@code simNanos} of experiment time take at the current rate. */
    long wallNanos(long simNanos) {
        return (long) Math.ceil(simNanos / anchor.rate);
    }

    private long parkNanos(long leftSimNanos) {
        return Math.max(1, Math.min(wallNanos(leftSimNanos), MAX_PARK.toNanos()));
    }

    @Override
    public void sleepUntil(long nanos) throws InterruptedException {
        long left;
        while ((left = nanos - nanoTime()) > 0) {
            if (Thread.interrupted()) {
                throw new InterruptedException("sleep interrupted");
            }
            LockSupport.parkNanos(this, parkNanos(left));
        }
        if (Thread.interrupted()) {
            throw new InterruptedException("sleep interrupted");
        }
    }

    @Override
    public void awaitUntil(Condition condition, long deadlineNanos) throws InterruptedException {
        if (deadlineNanos == Long.MAX_VALUE) {
            condition.await();
            return;
        }
        long left = deadlineNanos - nanoTime();
        if (left > 0) {
            condition.await(parkNanos(left), TimeUnit.NANOSECONDS);   // callers re-check in a loop
        }
    }

    @Override
    public String toString() {
        return String.format(java.util.Locale.ROOT, "PacedClock(%.2f×)", anchor.rate);
    }
}
