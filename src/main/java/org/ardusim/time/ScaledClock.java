package org.ardusim.time;

import java.util.Locale;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.locks.Condition;
import java.util.concurrent.locks.Lock;
import java.util.concurrent.locks.LockSupport;
import java.util.function.LongSupplier;

/**
 * {@link ExperimentClock#scaled}: the wall clock times a rate, which starts at the asked speed-up and may be lowered
 * (and raised back) by a pacer. A rate change re-anchors the clock at the current time, so it is continuous and
 * monotonic, and wakes every thread sleeping or waiting with a deadline on it, which recomputes its wall wait: no
 * wait polls. A holder (the embedded physics loop) may cap it at a horizon ({@link #holdAt}): the time it would have
 * run beyond is lost, so the clock only ever runs slower than its rate, and a wait's wall time at the rate is never
 * too long.
 */
final class ScaledClock implements ExperimentClock {

    private record Anchor(long wallNanos, long simNanos, double rate) {
    }

    private final LongSupplier wall;
    private final double asked;
    private final ClockKind kind;
    private final AtomicLong latest = new AtomicLong();
    /** Raw (anchored) time lost at the horizon: experiment time = raw − lost. */
    private final AtomicLong lost = new AtomicLong();
    private volatile long horizon = Long.MAX_VALUE;
    private final Set<Thread> sleepers = ConcurrentHashMap.newKeySet();
    private final Set<Timed> timedWaits = ConcurrentHashMap.newKeySet();
    private volatile Anchor anchor;
    private volatile double lowest;

    /** A clock at {@code speedup}× the wall clock {@code wall} (nanoseconds, monotonic), its zero now. */
    ScaledClock(double speedup, LongSupplier wall) {
        ExperimentClock.checkSpeedup(speedup);
        this.wall = wall;
        this.asked = speedup;
        this.lowest = speedup;
        this.kind = speedup == 1 ? ClockKind.WALL : ClockKind.SPED_UP;
        this.anchor = new Anchor(wall.getAsLong(), 0, speedup);
    }

    @Override
    public ClockKind kind() {
        return kind;
    }

    @Override
    public long nanoTime() {
        Anchor a = anchor;
        long raw = a.simNanos + scale(wall.getAsLong() - a.wallNanos, a.rate);
        long t = raw - lost.get();
        long h = horizon;
        if (t > h) {
            lost.accumulateAndGet(raw - h, Math::max);   // held: the time beyond the horizon is lost
            t = h;
        }
        return latest.accumulateAndGet(t, Math::max);   // monotonic across a concurrent rate change or hold
    }

    @Override
    public void holdAt(long horizonNanos) {
        horizon = horizonNanos;
    }

    @Override
    public long heldNanos() {
        return lost.get();
    }

    private static long scale(long wallNanos, double rate) {
        return rate == 1.0 ? wallNanos : (long) (wallNanos * rate);
    }

    @Override
    public double rate() {
        return anchor.rate;
    }

    @Override
    public double askedRate() {
        return asked;
    }

    @Override
    public double lowestRate() {
        return lowest;
    }

    @Override
    public void setRate(double rate) {
        if (!(rate > 0 && rate <= asked)) {
            throw new IllegalArgumentException("clock rate must be > 0 and at most the asked " + asked + ", got "
                    + rate);
        }
        synchronized (this) {
            long w = wall.getAsLong();
            Anchor a = anchor;
            if (rate == a.rate) {
                return;
            }
            long raw = a.simNanos + scale(w - a.wallNanos, a.rate);
            anchor = new Anchor(w, raw, rate);   // raw time continues; what was lost stays lost
            if (rate < lowest) {
                lowest = rate;
            }
        }
        for (Thread t : sleepers) {
            LockSupport.unpark(t);
        }
        for (Timed c : timedWaits) {
            c.wakeForRateChange();
        }
    }

    @Override
    public long wallNanosFor(long experimentNanos) {
        if (experimentNanos <= 0) {
            return 0;
        }
        double r = anchor.rate;
        double w = Math.ceil(experimentNanos / r);
        return w >= Long.MAX_VALUE ? Long.MAX_VALUE : Math.max(1, (long) w);
    }

    @Override
    public void sleepUntil(long nanos) throws InterruptedException {
        Thread me = Thread.currentThread();
        sleepers.add(me);   // before reading the rate: a change after this wakes us
        try {
            long left;
            while ((left = nanos - nanoTime()) > 0) {
                if (Thread.interrupted()) {
                    throw new InterruptedException("sleep interrupted");
                }
                LockSupport.parkNanos(this, wallNanosFor(left));
            }
        } finally {
            sleepers.remove(me);
        }
        if (Thread.interrupted()) {
            throw new InterruptedException("sleep interrupted");
        }
    }

    @Override
    public ClockCondition newCondition(Lock lock) {
        return new Timed(lock);
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "ExperimentClock(%s, %.3g× of %.3g×)", kind, anchor.rate, asked);
    }

    /** A condition whose timed waits last the wall time of their experiment deadline at the current rate. */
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
                timedWaits.add(this);   // before reading the rate: a change after this signals us
            }
            try {
                long left = deadlineNanos - nanoTime();
                if (left > 0) {
                    condition.await(wallNanosFor(left), TimeUnit.NANOSECONDS);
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

        /** The rate changed: every timed waiter recomputes its wall wait. */
        void wakeForRateChange() {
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
