package org.ardusim.protocol;

import java.util.concurrent.locks.LockSupport;

/** {@link Clock#system}: the JVM's monotonic clock times a speed-up; sleeps park for the wall time needed. */
final class SpedUpClock implements Clock {
    private final double speedup;
    private final long zeroNanos = System.nanoTime();

    SpedUpClock(double speedup) {
        if (!(speedup > 0) || Double.isInfinite(speedup)) {
            throw new IllegalArgumentException("speed-up must be > 0, got " + speedup);
        }
        this.speedup = speedup;
    }

    @Override
    public long nanoTime() {
        return (long) ((System.nanoTime() - zeroNanos) * speedup);
    }

    @Override
    public void sleepUntil(long nanos) throws InterruptedException {
        long left;
        while ((left = nanos - nanoTime()) > 0) {
            if (Thread.interrupted()) {
                throw new InterruptedException("sleep interrupted");
            }
            LockSupport.parkNanos(this, (long) Math.ceil(left / speedup));
        }
        if (Thread.interrupted()) {
            throw new InterruptedException("sleep interrupted");
        }
    }

    @Override
    public String toString() {
        return "Clock(speed-up " + speedup + ")";
    }
}
