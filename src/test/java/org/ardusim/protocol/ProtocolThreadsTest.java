package org.ardusim.protocol;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.time.Duration;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.locks.Lock;
import org.ardusim.time.ClockCondition;
import org.ardusim.time.ClockKind;
import org.ardusim.time.ExperimentClock;
import org.ardusim.time.ManualClock;
import org.junit.jupiter.api.Test;

class ProtocolThreadsTest {

    @Test
    void stopAllInterruptsSleepingThreadsAndJoinsThem() throws Exception {
        ProtocolThreads threads = new ProtocolThreads();
        Clock clock = Clock.of(ExperimentClock.wall());
        CountDownLatch sleeping = new CountDownLatch(2);
        for (int i = 0; i < 2; i++) {
            threads.start("sleeper" + i, () -> {
                sleeping.countDown();
                try {
                    clock.sleep(Duration.ofHours(1));
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            });
        }
        assertThat(sleeping.await(10, TimeUnit.SECONDS)).isTrue();
        assertThat(threads.stopAll(Duration.ofSeconds(10))).isEmpty();
        assertThat(threads.allEnded()).isTrue();
        assertThat(threads.threads()).extracting(Thread::getName).containsExactly("sleeper0", "sleeper1");
        assertThatThrownBy(() -> threads.start("late", () -> { })).isInstanceOf(IllegalStateException.class);
    }

    @Test
    void aThreadThatIgnoresInterruptsIsNamedAndOneThatThrowsIsRemembered() throws Exception {
        ProtocolThreads threads = new ProtocolThreads();
        CountDownLatch release = new CountDownLatch(1);
        threads.start("stubborn", () -> {
            while (release.getCount() > 0) {
                try {
                    release.await();
                } catch (InterruptedException ignored) {
                    // a badly written protocol thread
                }
            }
        });
        Thread bad = threads.start("bad", () -> {
            throw new IllegalStateException("boom");
        });
        bad.join(10_000);
        assertThat(threads.failures()).containsExactly("bad: java.lang.IllegalStateException: boom");
        assertThat(threads.stopAll(Duration.ofMillis(200))).containsExactly("stubborn");
        release.countDown();
    }

    @Test
    void theProtocolClockIsTheExperimentClockWithItsZeroAndItsSleeps() throws Exception {
        ExperimentClock experiment = ExperimentClock.scaled(10);
        Clock clock = Clock.of(experiment);
        long a = experiment.nanoTime();
        long b = clock.nanoTime();
        long c = experiment.nanoTime();
        assertThat(b).as("one zero: read between two reads of the experiment clock").isBetween(a, c);
        long wall0 = System.nanoTime();
        clock.sleep(Duration.ofSeconds(2));
        assertThat(experiment.nanoTime() - c).isGreaterThanOrEqualTo(2_000_000_000L);
        assertThat(System.nanoTime() - wall0).as("2 s at ×10 last at least 0.2 s of wall time")
                .isGreaterThanOrEqualTo(200_000_000L);
    }

    @Test
    void awaitingAFutureCountsExperimentTime() throws Exception {
        ManualClock experiment = new ManualClock();
        Clock clock = Clock.of(experiment);
        CompletableFuture<Void> never = new CompletableFuture<>();
        CompletableFuture<Boolean> result = new CompletableFuture<>();
        Thread waiter = new Thread(() -> {
            try {
                result.complete(clock.await(never, Duration.ofSeconds(5)));
            } catch (InterruptedException e) {
                result.completeExceptionally(e);
            }
        });
        waiter.start();
        assertThat(experiment.awaitWaiters(1, Duration.ofSeconds(10))).as("the waiter waits on the clock").isTrue();
        experiment.advanceBy(4_999_999_999L);
        assertThat(result).as("no time out before 5 s of experiment time, however long it takes").isNotDone();
        experiment.advanceBy(1);
        assertThat(result.get(10, TimeUnit.SECONDS)).as("timed out at 5 s").isFalse();
        waiter.join(10_000);
        CompletableFuture<Void> done = CompletableFuture.completedFuture(null);
        assertThat(clock.await(done, Duration.ZERO)).isTrue();
    }

    @Test
    void protocolThreadsAreTheExperimentClocksThreads() throws Exception {
        List<String> made = new CopyOnWriteArrayList<>();
        ExperimentClock wall = ExperimentClock.wall();
        ExperimentClock counting = new ExperimentClock() {
            @Override public ClockKind kind() { return wall.kind(); }
            @Override public long nanoTime() { return wall.nanoTime(); }
            @Override public void sleepUntil(long nanos) throws InterruptedException { wall.sleepUntil(nanos); }
            @Override public double rate() { return 1; }
            @Override public double askedRate() { return 1; }
            @Override public void setRate(double rate) { }
            @Override public double lowestRate() { return 1; }
            @Override public long wallNanosFor(long nanos) { return wall.wallNanosFor(nanos); }
            @Override public ClockCondition newCondition(Lock lock) { return wall.newCondition(lock); }
            @Override public Thread newThread(String name, Runnable body) {
                made.add(name);
                return ExperimentClock.super.newThread(name, body);
            }
        };
        ProtocolThreads threads = new ProtocolThreads(counting);
        threads.start("uav0-talker", () -> { }).join(10_000);
        assertThat(made).containsExactly("uav0-talker");
        assertThat(threads.allEnded()).isTrue();
    }
}
