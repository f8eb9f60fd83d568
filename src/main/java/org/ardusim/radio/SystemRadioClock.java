package org.ardusim.radio;

import java.util.concurrent.TimeUnit;
import java.util.concurrent.locks.Condition;

/**
 * Wall time from {@link System#nanoTime()}, optionally sped up: with factor k one real second is
 * k experiment seconds, and a wait of d experiment nanoseconds lasts d/k real ones.
 */
public final class SystemRadioClock implements RadioClock {

    private final double speedUp;
    private final long originReal = System.nanoTime();

    public SystemRadioClock() {
        this(1.0);
    }

    public SystemRadioClock(double speedUp) {
        if (!(speedUp > 0) || !Double.isFinite(speedUp)) {
            throw new IllegalArgumentException("speed-up factor must be positive, got " + speedUp);
        }
        this.speedUp = speedUp;
    }

    public double speedUp() {
        return speedUp;
    }

    @Override
    public long nanoTime() {
        long real = System.nanoTime() - originReal;
        return speedUp == 1.0 ? real : (long) (real * speedUp);
    }

    @Override
    public void awaitUntil(Condition condition, long deadlineNanos) throws InterruptedException {
        if (deadlineNanos == Long.MAX_VALUE) {
            condition.await();
            return;
        }
        long remaining = deadlineNanos - nanoTime();
        if (remaining <= 0) {
            return;
        }
        long realNanos = speedUp == 1.0 ? remaining : (long) Math.ceil(remaining / speedUp);
        condition.await(Math.max(1, realNanos), TimeUnit.NANOSECONDS);
    }
}
