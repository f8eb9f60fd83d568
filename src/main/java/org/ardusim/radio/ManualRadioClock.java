package org.ardusim.radio;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.locks.Condition;

/**
 * A clock that moves only when told to: for exact-timing tests and lockstep simulation. Waiters
 * sleep untimed and are woken by the {@link #onAdvance(Runnable)} actions after every move.
 */
public final class ManualRadioClock implements RadioClock {

    private volatile long nowNanos;
    private final List<Runnable> listeners = new CopyOnWriteArrayList<>();

    public ManualRadioClock() {
        this(0);
    }

    public ManualRadioClock(long startNanos) {
        this.nowNanos = startNanos;
    }

    @Override
    public long nanoTime() {
        return nowNanos;
    }

    /** Moves time to {@code timeNanos} (never backwards) and wakes waiters. */
    public void advanceTo(long timeNanos) {
        synchronized (this) {
            if (timeNanos < nowNanos) {
                throw new IllegalArgumentException("time cannot go back from " + nowNanos + " to " + timeNanos);
            }
            nowNanos = timeNanos;
        }
        for (Runnable listener : listeners) {
            listener.run();
        }
    }

    /** Moves time forward by {@code deltaNanos} and wakes waiters. */
    public void advanceBy(long deltaNanos) {
        if (deltaNanos < 0) {
            throw new IllegalArgumentException("negative advance " + deltaNanos);
        }
        synchronized (this) {
            nowNanos += deltaNanos;
        }
        for (Runnable listener : listeners) {
            listener.run();
        }
    }

    @Override
    public void awaitUntil(Condition condition, long deadlineNanos) throws InterruptedException {
        if (nowNanos >= deadlineNanos) {
            return;
        }
        condition.await();
    }

    @Override
    public void onAdvance(Runnable action) {
        listeners.add(action);
    }
}
