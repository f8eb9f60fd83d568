package org.ardusim.time;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.time.Duration;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.concurrent.locks.ReentrantLock;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * A clock moved only by its owner: waits end exactly when it reaches their deadline, whatever the threads'
 * scheduling; futures are awaited in its time. Real threads; the test moves the clock once they wait on it.
 */
@Timeout(value = 60, unit = TimeUnit.SECONDS)
class ManualClockTest {

    @Test
    void aSleeperWakesWhenTheClockReachesItsInstantAndNotBefore() throws Exception {
        ManualClock c = new ManualClock();
        CompletableFuture<Long> woke = new CompletableFuture<>();
        Thread sleeper = new Thread(() -> {
            try {
                c.sleepUntil(2_000);
                woke.complete(c.nanoTime());
            } catch (InterruptedException e) {
                woke.completeExceptionally(e);
            }
        });
        sleeper.start();
        assertThat(c.awaitWaiters(1, Duration.ofSeconds(10))).isTrue();
        c.advanceTo(1_999);
        assertThat(c.awaitWaiters(1, Duration.ofSeconds(10))).as("still sleeping at 1999 ns").isTrue();
        assertThat(woke).isNotDone();
        c.advanceBy(1);
        assertThat(woke.get(10, TimeUnit.SECONDS)).isEqualTo(2_000);
        sleeper.join(10_000);
        assertThat(c.waiters()).isZero();
    }

    @Test
    void aTimedConditionWaitEndsAtItsDeadline() throws Exception {
        ManualClock c = new ManualClock(1_000);
        ReentrantLock lock = new ReentrantLock();
        ClockCondition cond = c.newCondition(lock);
        CompletableFuture<Long> done = new CompletableFuture<>();
        Thread waiter = new Thread(() -> {
            lock.lock();
            try {
                while (c.nanoTime() < 5_000) {
                    cond.awaitUntil(5_000);
                }
                done.complete(c.nanoTime());
            } catch (InterruptedException e) {
                done.completeExceptionally(e);
            } finally {
                lock.unlock();
            }
        });
        waiter.start();
        assertThat(c.awaitWaiters(1, Duration.ofSeconds(10))).isTrue();
        c.advanceTo(4_000);
        assertThat(c.awaitWaiters(1, Duration.ofSeconds(10))).isTrue();
        assertThat(done).isNotDone();
        c.advanceTo(6_000);
        assertThat(done.get(10, TimeUnit.SECONDS)).isEqualTo(6_000);
        waiter.join(10_000);
    }

    @Test
    void aFutureIsAwaitedInExperimentTime() throws Exception {
        ManualClock c = new ManualClock();
        CompletableFuture<String> answer = new CompletableFuture<>();
        CompletableFuture<Object> got = new CompletableFuture<>();
        Thread waiter = new Thread(() -> {
            try {
                got.complete(c.get(answer, 1_000_000));
            } catch (TimeoutException | ExecutionException | InterruptedException e) {
                got.complete(e);
            }
        });
        waiter.start();
        assertThat(c.awaitWaiters(1, Duration.ofSeconds(10))).isTrue();
        answer.complete("ack");
        assertThat(got.get(10, TimeUnit.SECONDS)).isEqualTo("ack");

        CompletableFuture<String> silent = new CompletableFuture<>();
        CompletableFuture<Object> late = new CompletableFuture<>();
        Thread second = new Thread(() -> {
            try {
                late.complete(c.get(silent, 1_000_000));
            } catch (TimeoutException | ExecutionException | InterruptedException e) {
                late.complete(e);
            }
        });
        second.start();
        assertThat(c.awaitWaiters(1, Duration.ofSeconds(10))).isTrue();
        c.advanceBy(1_000_000);
        assertThat(late.get(10, TimeUnit.SECONDS)).isInstanceOf(TimeoutException.class);

        CompletableFuture<String> failed = CompletableFuture.failedFuture(new IllegalStateException("no"));
        assertThatThrownBy(() -> c.join(failed)).isInstanceOf(ExecutionException.class)
                .hasCauseInstanceOf(IllegalStateException.class);
        waiter.join(10_000);
        second.join(10_000);
    }

    @Test
    void itMovesOnlyForwardAndHasNoRate() {
        ManualClock c = new ManualClock(10);
        assertThat(c.kind()).isEqualTo(ClockKind.MANUAL);
        assertThat(c.kind().followsWall()).isFalse();
        c.advanceBy(5);
        assertThat(c.nanoTime()).isEqualTo(15);
        assertThatThrownBy(() -> c.advanceTo(14)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> c.setRate(1)).isInstanceOf(UnsupportedOperationException.class);
        assertThat(c.wallNanosFor(1)).isEqualTo(Long.MAX_VALUE);
    }
}
