package org.ardusim.time;

import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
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
 * monotonic; a faster rate wakes every thread sleeping or waiting with a deadline on it, which recomputes its wall
 * wait (a slower one wakes nobody: those waits end early and are recomputed then): no wait polls. A holder (the embedded physics loop) may cap it at a horizon ({@link #holdAt}): the time it would have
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
        boolean faster;
        synchronized (this) {
            long w = wall.getAsLong();
            Anchor a = anchor;
            if (rate == a.rate) {
                return;
            }
            faster = rate > a.rate;
            long raw = a.simNanos + scale(w - a.wallNanos, a.rate);
            anchor = new Anchor(w, raw, rate);   // raw time continues; what was lost stays lost
            if (rate < lowest) {
                lowest = rate;
            }
        }
        if (faster) {
            wakeForFasterRate();
        }
    }

    /**
     * The clock runs faster: every wall wait computed before is too long, so every sleeper and timed waiter is woken
     * to recompute it. (A slower rate needs nobody woken: a wait computed at the faster rate ends early and is
     * recomputed then.) The timed waiters are signalled one lock at a time, each lock taken once however many of its
     * conditions wait: the radio medium's one lock guards two conditions per UAV, and taking it once per condition,
     * against every radio thread wanting it, stalled the pacer's thread (the physics loop) for seconds at 1000 UAVs.
     */
    private void wakeForFasterRate() {
        for (Thread t : sleepers) {
            LockSupport.unpark(t);
        }
        Map<Lock, List<Timed>> byLock = new IdentityHashMap<>();
        for (Timed c : timedWaits) {
            byLock.computeIfAbsent(c.lock, k -> new ArrayList<>()).add(c);
        }
        byLock.forEach((lock, conditions) -> {
            lock.lock();
            try {
                for (Timed c : conditions) {
                    c.signalTimedWaiters();
                }
            } finally {
                lock.unlock();
            }
        });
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

        /** The rate rose: every timed waiter recomputes its wall wait. Called with {@link #lock} held. */
        void signalTimedWaiters() {
            if (timedWaiters > 0) {
                condition.signalAll();
            }
        }
    }
}
