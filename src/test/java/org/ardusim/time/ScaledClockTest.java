package org.ardusim.time;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.locks.ReentrantLock;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * Wall time times a rate: one zero, sleeps and timed waits that last their experiment time in wall time, a rate
 * that a pacer lowers and raises without a jump, and threads that follow a change of the rate at once. Real threads
 * and the real wall clock; bounds are lower bounds (never "faster than"), and waits that would take 10 s without
 * the rule they test are awaited with a 5 s limit.
 */
@Timeout(value = 60, unit = TimeUnit.SECONDS)
class ScaledClockTest {
    private final AtomicLong wall = new AtomicLong(1_000_000_000L);

    @Test
    void aRateChangeContinuesFromTheCurrentTime() {
        ScaledClock c = new ScaledClock(2, wall::get);
        assertThat(c.nanoTime()).as("the zero is when the clock was made").isZero();
        wall.addAndGet(1_000_000_000L);
        assertThat(c.nanoTime()).isEqualTo(2_000_000_000L);
        c.setRate(1.5);
        assertThat(c.nanoTime()).as("no jump at the change").isEqualTo(2_000_000_000L);
        wall.addAndGet(2_000_000_000L);
        assertThat(c.nanoTime()).isEqualTo(5_000_000_000L);
        assertThat(c.wallNanosFor(3_000_000_000L)).as("wall time of 3 experiment seconds at 1.5×")
                .isEqualTo(2_000_000_000L);
        assertThat(c.rate()).isEqualTo(1.5);
        assertThat(c.askedRate()).isEqualTo(2);
        assertThat(c.lowestRate()).isEqualTo(1.5);
        c.setRate(2);
        assertThat(c.lowestRate()).as("the lowest stays").isEqualTo(1.5);
    }

    @Test
    void aHeldClockStopsAtItsHorizonAndGoesOnFromThereWhenReleased() {
        ScaledClock c = new ScaledClock(2, wall::get);
        c.holdAt(3_000_000_000L);
        wall.addAndGet(1_000_000_000L);
        assertThat(c.nanoTime()).as("below the horizon: runs").isEqualTo(2_000_000_000L);
        wall.addAndGet(2_000_000_000L);
        assertThat(c.nanoTime()).as("held at the horizon").isEqualTo(3_000_000_000L);
        assertThat(c.heldNanos()).isEqualTo(3_000_000_000L);
        c.holdAt(Long.MAX_VALUE);
        assertThat(c.nanoTime()).as("no jump when released").isEqualTo(3_000_000_000L);
        wall.addAndGet(500_000_000L);
        assertThat(c.nanoTime()).isEqualTo(4_000_000_000L);
        c.setRate(1);
        wall.addAndGet(1_000_000_000L);
        assertThat(c.nanoTime()).as("a rate change keeps what was lost lost").isEqualTo(5_000_000_000L);
    }

    @Test
    void theRateStaysWithinZeroAndTheAskedSpeedup() {
        ScaledClock c = new ScaledClock(2, wall::get);
        assertThatThrownBy(() -> c.setRate(2.5)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("at most the asked 2.0");
        assertThatThrownBy(() -> c.setRate(0)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> c.setRate(Double.NaN)).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void oneLimitForTheSpeedupWithAOneLineMessage() {
        for (double bad : new double[] {0, -1, 100.5, Double.NaN, Double.POSITIVE_INFINITY}) {
            assertThatThrownBy(() -> ExperimentClock.scaled(bad)).isInstanceOf(IllegalArgumentException.class)
                    .hasMessage("speed-up must be > 0 and at most 100, got " + bad);
        }
        assertThat(ExperimentClock.scaled(ExperimentClock.MAX_SPEEDUP).kind()).isEqualTo(ClockKind.SPED_UP);
        assertThat(ExperimentClock.scaled(0.5).kind()).isEqualTo(ClockKind.SPED_UP);
        assertThat(ExperimentClock.wall().kind()).isEqualTo(ClockKind.WALL);
        assertThat(ExperimentClock.wall().kind().followsWall()).isTrue();
    }

    @Test
    void aSleepOfTwoExperimentSecondsAtTenTimesLastsAtLeastAFifthOfAWallSecond() throws Exception {
        ExperimentClock c = ExperimentClock.scaled(10);
        long t0 = c.nanoTime();
        long wall0 = System.nanoTime();
        c.sleep(Duration.ofSeconds(2));
        assertThat(c.nanoTime() - t0).isGreaterThanOrEqualTo(2_000_000_000L);
        assertThat(System.nanoTime() - wall0).isGreaterThanOrEqualTo(200_000_000L);
    }

    @Test
    void aTimedWaitOnAClockConditionLastsItsExperimentTimeAndASignalEndsItEarly() throws Exception {
        ExperimentClock c = ExperimentClock.scaled(10);
        ReentrantLock lock = new ReentrantLock();
        ClockCondition cond = c.newCondition(lock);
        long wall0 = System.nanoTime();
        long deadline = c.nanoTime() + 1_000_000_000L;
        lock.lock();
        try {
            while (c.nanoTime() < deadline) {
                cond.awaitUntil(deadline);
            }
        } finally {
            lock.unlock();
        }
        assertThat(System.nanoTime() - wall0).as("1 s at ×10: at least 0.1 s of wall time")
                .isGreaterThanOrEqualTo(100_000_000L);

        CountDownLatch waiting = new CountDownLatch(1);
        CompletableFuture<Long> wokeAt = new CompletableFuture<>();
        Thread waiter = new Thread(() -> {
            lock.lock();
            try {
                waiting.countDown();
                cond.awaitUntil(c.nanoTime() + Duration.ofHours(1).toNanos());
                wokeAt.complete(c.nanoTime());
            } catch (InterruptedException e) {
                wokeAt.completeExceptionally(e);
            } finally {
                lock.unlock();
            }
        });
        waiter.start();
        assertThat(waiting.await(10, TimeUnit.SECONDS)).isTrue();
        lock.lock();   // the waiter holds the lock until it waits
        try {
            cond.signalAll();
        } finally {
            lock.unlock();
        }
        assertThat(wokeAt.get(10, TimeUnit.SECONDS)).as("woken by the signal, long before its hour")
                .isLessThan(c.nanoTime() + 1);
        waiter.join(10_000);
    }

    @Test
    void aSleeperFollowsARaiseOfTheRateAtOnce() throws Exception {
        ExperimentClock c = ExperimentClock.scaled(10);
        c.setRate(0.1);   // 1 s of experiment time is now 10 s of wall time
        CompletableFuture<Void> slept = new CompletableFuture<>();
        Thread sleeper = new Thread(() -> {
            try {
                c.sleep(Duration.ofSeconds(1));
                slept.complete(null);
            } catch (InterruptedException e) {
                slept.completeExceptionally(e);
            }
        });
        sleeper.start();
        c.setRate(10);   // now 0.1 s: woken and recomputed, not left parked for 10 s
        slept.get(5, TimeUnit.SECONDS);
        sleeper.join(10_000);
    }

    @Test
    void aTimedWaiterFollowsARaiseOfTheRateAtOnce() throws Exception {
        ExperimentClock c = ExperimentClock.scaled(10);
        c.setRate(0.1);
        ReentrantLock lock = new ReentrantLock();
        ClockCondition cond = c.newCondition(lock);
        CompletableFuture<Void> done = new CompletableFuture<>();
        Thread waiter = new Thread(() -> {
            lock.lock();
            try {
                long deadline = c.nanoTime() + 1_000_000_000L;
                while (c.nanoTime() < deadline) {
                    cond.awaitUntil(deadline);
                }
                done.complete(null);
            } catch (InterruptedException e) {
                done.completeExceptionally(e);
            } finally {
                lock.unlock();
            }
        });
        waiter.start();
        c.setRate(10);
        done.get(5, TimeUnit.SECONDS);
        waiter.join(10_000);
    }

    @Test
    void aRaiseWakesEveryTimedWaiterOfASharedLockTakingTheLockOnce() throws Exception {
        ExperimentClock c = ExperimentClock.scaled(10);
        c.setRate(0.1);   // each waiter's second of experiment time is 10 s of wall time
        AtomicInteger takenBySetRate = new AtomicInteger();
        Thread[] pacer = new Thread[1];
        ReentrantLock lock = new ReentrantLock() {
            @Override
            public void lock() {
                if (Thread.currentThread() == pacer[0]) {
                    takenBySetRate.incrementAndGet();
                }
                super.lock();
            }
        };
        int n = 50;
        CountDownLatch waiting = new CountDownLatch(n);
        CountDownLatch done = new CountDownLatch(n);
        List<Thread> waiters = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            ClockCondition cond = c.newCondition(lock);   // one condition each, one lock for all: the radio medium
            Thread w = new Thread(() -> {
                lock.lock();
                try {
                    long deadline = c.nanoTime() + 1_000_000_000L;
                    waiting.countDown();
                    while (c.nanoTime() < deadline) {
                        cond.awaitUntil(deadline);
                    }
                    done.countDown();
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                } finally {
                    lock.unlock();
                }
            });
            waiters.add(w);
            w.start();
        }
        assertThat(waiting.await(10, TimeUnit.SECONDS)).isTrue();
        lock.lock();   // every waiter counted down holding the lock: once it is free, all of them wait
        lock.unlock();
        pacer[0] = Thread.currentThread();
        c.setRate(10);   // now 0.1 s each: all woken and recomputed, not left parked for 10 s
        pacer[0] = null;
        assertThat(done.await(5, TimeUnit.SECONDS)).as("every waiter followed the raise").isTrue();
        assertThat(takenBySetRate.get()).as("the shared lock taken once, not once per condition").isEqualTo(1);
        for (Thread w : waiters) {
            w.join(10_000);
        }
    }

    @Test
    void aSlowerRateWakesNobodyAndAWaitStillEndsOnTime() throws Exception {
        ExperimentClock c = ExperimentClock.scaled(10);
        ReentrantLock lock = new ReentrantLock();
        ClockCondition cond = c.newCondition(lock);
        CompletableFuture<Long> endedAt = new CompletableFuture<>();
        long deadline = c.nanoTime() + 2_000_000_000L;   // 0.2 s of wall time at 10×
        Thread waiter = new Thread(() -> {
            lock.lock();
            try {
                while (c.nanoTime() < deadline) {
                    cond.awaitUntil(deadline);
                }
                endedAt.complete(c.nanoTime());
            } catch (InterruptedException e) {
                endedAt.completeExceptionally(e);
            } finally {
                lock.unlock();
            }
        });
        waiter.start();
        c.setRate(5);   // its wall wait, computed at 10×, ends early: it recomputes and waits on
        assertThat(endedAt.get(10, TimeUnit.SECONDS)).as("never before its experiment-time deadline")
                .isGreaterThanOrEqualTo(deadline);
        waiter.join(10_000);
    }

    @Test
    void aSleepEndsOnAnInterrupt() throws Exception {
        ExperimentClock c = ExperimentClock.wall();
        CompletableFuture<Throwable> ended = new CompletableFuture<>();
        Thread sleeper = new Thread(() -> {
            try {
                c.sleep(Duration.ofHours(1));
                ended.complete(null);
            } catch (InterruptedException e) {
                ended.complete(e);
            }
        });
        sleeper.start();
        sleeper.interrupt();
        assertThat(ended.get(10, TimeUnit.SECONDS)).isInstanceOf(InterruptedException.class);
    }

    @Test
    void theExperimentThreadsAreDaemonsNotStarted() {
        Thread t = ExperimentClock.wall().newThread("uav3-talker", () -> { });
        assertThat(t.getName()).isEqualTo("uav3-talker");
        assertThat(t.isDaemon()).isTrue();
        assertThat(t.getState()).isEqualTo(Thread.State.NEW);
    }
}
