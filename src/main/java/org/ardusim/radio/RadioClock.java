package org.ardusim.radio;

import java.util.concurrent.locks.Condition;

/**
 * The experiment clock the medium decides every outcome on. Implementations: {@link SystemRadioClock}
 * (wall time, optionally sped up) and {@link ManualRadioClock} (moved by a test or a lockstep loop).
 */
public interface RadioClock {

    /** Experiment time in nanoseconds; monotonic, arbitrary origin. */
    long nanoTime();

    /**
     * Waits on {@code condition}, whose lock the caller holds, until it is signalled, the thread is
     * interrupted, or this clock reaches {@code deadlineNanos} ({@link Long#MAX_VALUE}: no
     * deadline). May return early (spurious wake-up); callers re-check their state in a loop.
     */
    void awaitUntil(Condition condition, long deadlineNanos) throws InterruptedException;

    /**
     * Registers an action this clock runs after each jump of its time, so that waiters of a clock
     * that does not flow by itself can be woken. Clocks that flow (the system clock) never call it.
     */
    default void onAdvance(Runnable action) {}
}
