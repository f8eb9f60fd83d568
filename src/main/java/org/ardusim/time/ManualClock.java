package org.ardusim.time;

import java.time.Duration;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.locks.Condition;
import java.util.concurrent.locks.Lock;

/**
 * An experiment clock that moves only when its owner moves it ({@link #advanceTo}, {@link #advanceBy}): for
 * exact-timing tests and lockstep hosts. Sleepers and timed waiters wait without a wall timeout and are woken by
 * every move, so a wait ends exactly when the clock reaches its deadline, whatever the threads' scheduling.
 */
public final class ManualClock implements ExperimentClock {
    private volatile long nowNanos;
    private final Object sleep = new Object();
    private final Set<Timed> timedWaits = ConcurrentHashMap.newKeySet();
    private int waiters;   // guarded by sleep

    /** A clock at 0. */
    public ManualClock() {
        this(0);
    }

    /** A clock at {@code startNanos}. */
    public ManualClock(long startNanos) {
        this.nowNanos = startNanos;
    }

    @Override
    public ClockKind kind() {
        return ClockKind.MANUAL;
    }

    @Override
    public long nanoTime() {
        return nowNanos;
    }

    /** Moves time to {@code timeNanos} (never backwards) and wakes the threads waiting on this clock. */
    public void advanceTo(long timeNanos) {
        synchronized (sleep) {
            if (timeNanos < nowNanos) {
                throw new IllegalArgumentException("time cannot go back from " + nowNanos + " to " + timeNanos);
            }
            nowNanos = timeNanos;
            sleep.notifyAll();
        }
        for (Timed c : timedWaits) {
            c.wake();
        }
    }

    /** Moves time forward by {@code deltaNanos} and wakes the threads waiting on this clock. */
    public void advanceBy(long deltaNanos) {
        if (deltaNanos < 0) {
            throw new IllegalArgumentException("negative advance " + deltaNanos);
        }
        long target;
        synchronized (sleep) {
            target = ExperimentClock.saturatedAdd(nowNanos, deltaNanos);
        }
        advanceTo(target);
    }

    /**
     * Waits (wall time, at most {@code timeout}) until at least {@code n} threads sleep or wait with a deadline on
     * this clock: a test moves the clock once the threads it drives have reached their waits. False on timeout.
     */
    public boolean awaitWaiters(int n, Duration timeout) throws InterruptedException {
        long end = System.nanoTime() + timeout.toNanos();
        synchronized (sleep) {
            long left;
            while (waiters < n) {
                if ((left = end - System.nanoTime()) <= 0) {
                    return false;
                }
                java.util.concurrent.TimeUnit.NANOSECONDS.timedWait(sleep, left);
            }
            return true;
        }
    }

    /** Threads sleeping or waiting with a deadline on this clock now. */
    public int waiters() {
        synchronized (sleep) {
            return waiters;
        }
    }

    private void waiting(int delta) {
        synchronized (sleep) {
            waiters += delta;
            sleep.notifyAll();
        }
    }

    @Override
    public void sleepUntil(long nanos) throws InterruptedException {
        synchronized (sleep) {
            if (nowNanos < nanos) {
                waiters++;
                sleep.notifyAll();
                try {
                    while (nowNanos < nanos) {
                        sleep.wait();
                    }
                } finally {
                    waiters--;
                }
            }
        }
        if (Thread.interrupted()) {
            throw new InterruptedException("sleep interrupted");
        }
    }

    /** 0: this clock does not flow by itself. */
    @Override
    public double rate() {
        return 0;
    }

    @Override
    public double askedRate() {
        return 0;
    }

    @Override
    public void setRate(double rate) {
        throw new UnsupportedOperationException("a manual clock has no rate: it moves when told");
    }

    @Override
    public double lowestRate() {
        return 0;
    }

    @Override
    public long wallNanosFor(long experimentNanos) {
        return experimentNanos <= 0 ? 0 : Long.MAX_VALUE;
    }

    @Override
    public ClockCondition newCondition(Lock lock) {
        return new Timed(lock);
    }

    @Override
    public String toString() {
        return "ManualClock(" + nowNanos + " ns)";
    }

    /** Timed waits wait untimed and are woken by every move of the clock. */
    private final class Timed implements ClockCondition {
        private final Lock lock;
        private final Condition condition;
        private int timedWaiters;   // guarded by lock

        Timed(Lock lock) {
            this.lock = lock;
            this.condition = lock.newCondition();
        }

        @Override
        public void awaitUntil(long deadlineNanos) throws InterruptedException {
            if (deadlineNanos == Long.MAX_VALUE) {
                condition.await();
                return;
            }
            if (timedWaiters++ == 0) {
                timedWaits.add(this);   // before reading the time: a move after this wakes us
            }
            try {
                if (nowNanos < deadlineNanos) {
                    waiting(1);
                    try {
                        condition.await();
                    } finally {
                        waiting(-1);
                    }
                }
            } finally {
                if (--timedWaiters == 0) {
                    timedWaits.remove(this);
                }
            }
        }

        @Override
        public void signal() {
            condition.signal();
        }

        @Override
        public void signalAll() {
            condition.signalAll();
        }

        void wake() {
            lock.lock();
            try {
                if (timedWaiters > 0) {
                    condition.signalAll();
                }
            } finally {
                lock.unlock();
            }
        }
    }
}
