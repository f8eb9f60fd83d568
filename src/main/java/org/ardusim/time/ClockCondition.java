package org.ardusim.time;

/**
 * A condition of a caller's lock whose timed waits are in experiment time, made by
 * {@link ExperimentClock#newCondition}. Every wait of an experiment thread for another thread, with or without a
 * deadline, goes through one of these (or through {@link ExperimentClock#sleepUntil}), and so does its signal: a
 * clock that jumps (virtual time) has to know which threads wait and when they are woken.
 *
 * <p>As with {@link java.util.concurrent.locks.Condition}, the caller holds the lock for every method, and a wait
 * may return early (a signal, a rate change, a spurious wake-up): callers re-check their state in a loop.
 */
public interface ClockCondition {

    /**
     * Waits until signalled, interrupted, or the clock reaches {@code deadlineNanos} (experiment time;
     * {@link Long#MAX_VALUE}: no deadline); returns at once when the deadline has passed.
     */
    void awaitUntil(long deadlineNanos) throws InterruptedException;

    /** Waits until signalled or interrupted. */
    default void await() throws InterruptedException {
        awaitUntil(Long.MAX_VALUE);
    }

    /** Wakes one waiting thread. */
    void signal();

    /** Wakes every waiting thread. */
    void signalAll();
}
