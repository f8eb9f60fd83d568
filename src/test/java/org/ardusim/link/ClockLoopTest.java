package org.ardusim.link;

import static org.assertj.core.api.Assertions.assertThat;

import java.time.Duration;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;
import org.ardusim.time.ExperimentClock;
import org.ardusim.time.ManualClock;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/** The clock loop runs tasks and timers in order on one experiment thread, on sped-up and manual clocks alike. */
@Timeout(value = 30, unit = TimeUnit.SECONDS)
class ClockLoopTest {
    private static final long MS = 1_000_000L;

    private static boolean threadAlive(String name) {
        return Thread.getAllStackTraces().keySet().stream().anyMatch(t -> t.getName().equals(name) && t.isAlive());
    }

    /** Runs an empty task through the loop and waits for it: everything submitted before has run. */
    private static void roundTrip(ClockLoop loop) throws InterruptedException {
        CountDownLatch done = new CountDownLatch(1);
        loop.execute(done::countDown);
        assertThat(done.await(10, TimeUnit.SECONDS)).as("the loop runs a task").isTrue();
    }

    @Test
    void tasksRunInSubmissionOrderOnTheLoopThread() throws Exception {
        try (ClockLoop loop = new ClockLoop("test-clock-loop-tasks", ExperimentClock.scaled(1))) {
            List<Integer> ran = Collections.synchronizedList(new ArrayList<>());
            AtomicBoolean allInLoop = new AtomicBoolean(true);
            CountDownLatch done = new CountDownLatch(1);
            for (int i = 0; i < 1000; i++) {
                int n = i;
                loop.execute(() -> {
                    allInLoop.compareAndSet(true, loop.inLoop());
                    ran.add(n);
                    if (n == 500) {
                        loop.execute(() -> ran.add(-1));   // queued from the loop: after what was queued before
                    }
                });
            }
            loop.execute(done::countDown);
            assertThat(done.await(10, TimeUnit.SECONDS)).isTrue();
            roundTrip(loop);
            assertThat(loop.inLoop()).isFalse();
            assertThat(allInLoop).isTrue();
            assertThat(ran).hasSize(1001);
            List<Integer> outer = new ArrayList<>(ran);
            outer.remove(Integer.valueOf(-1));
            assertThat(outer).as("submission order").isSorted().hasSize(1000);
            assertThat(ran.indexOf(-1)).isGreaterThan(ran.indexOf(500));
        }
    }

    @Test
    void timersFireByDeadlineThenBySubmission() throws Exception {
        ManualClock clock = new ManualClock();
        try (ClockLoop loop = new ClockLoop("test-clock-loop-timers", clock)) {
            List<String> fired = Collections.synchronizedList(new ArrayList<>());
            CountDownLatch all = new CountDownLatch(5);
            for (String[] t : new String[][] {{"c", "30"}, {"a1", "10"}, {"b", "20"}, {"a2", "10"}, {"a3", "10"}}) {
                loop.schedule(() -> {
                    fired.add(t[0]);
                    all.countDown();
                }, Long.parseLong(t[1]) * MS);
            }
            clock.advanceTo(100 * MS);
            assertThat(all.await(10, TimeUnit.SECONDS)).isTrue();
            assertThat(fired).containsExactly("a1", "a2", "a3", "b", "c");
        }
    }

    @Test
    void aTimerOnASpedUpClockFiresAfterItsExperimentTimeDelay() throws Exception {
        ExperimentClock clock = ExperimentClock.scaled(20);
        try (ClockLoop loop = new ClockLoop("test-clock-loop-scaled", clock)) {
            AtomicLong firedAt = new AtomicLong();
            AtomicLong firedWall = new AtomicLong();
            CountDownLatch done = new CountDownLatch(1);
            long wall0 = System.nanoTime();
            long t0 = clock.nanoTime();
            loop.schedule(() -> {
                firedAt.set(clock.nanoTime());
                firedWall.set(System.nanoTime());
                done.countDown();
            }, 1000 * MS);
            assertThat(done.await(10, TimeUnit.SECONDS)).isTrue();
            assertThat(firedAt.get() - t0).as("1 s of experiment time").isGreaterThanOrEqualTo(1000 * MS);
            assertThat(firedWall.get() - wall0).as("1 s at ×20 is at least 50 ms of wall time")
                    .isGreaterThanOrEqualTo(50 * MS);
        }
    }

    @Test
    void aCancelledTimerIsSkipped() throws Exception {
        ManualClock clock = new ManualClock();
        try (ClockLoop loop = new ClockLoop("test-clock-loop-cancel", clock)) {
            AtomicBoolean cancelledRan = new AtomicBoolean();
            CountDownLatch later = new CountDownLatch(1);
            Cancellable c = loop.schedule(() -> cancelledRan.set(true), 10 * MS);
            loop.schedule(later::countDown, 20 * MS);
            c.cancel();
            clock.advanceTo(30 * MS);
            assertThat(later.await(10, TimeUnit.SECONDS)).isTrue();
            roundTrip(loop);
            assertThat(cancelledRan).isFalse();
        }
    }

    @Test
    void onAManualClockATimerFiresOnlyOnceTheClockPassesItsDeadline() throws Exception {
        ManualClock clock = new ManualClock();
        try (ClockLoop loop = new ClockLoop("test-clock-loop-manual", clock)) {
            AtomicLong firedAt = new AtomicLong(-1);
            CountDownLatch fired = new CountDownLatch(1);
            loop.schedule(() -> {
                firedAt.set(clock.nanoTime());
                fired.countDown();
            }, 100 * MS);
            assertThat(clock.awaitWaiters(1, Duration.ofSeconds(10))).as("the loop waits for the deadline").isTrue();

            CountDownLatch earlier = new CountDownLatch(1);   // an earlier timer while the loop waits for a later one
            loop.schedule(earlier::countDown, 50 * MS);
            clock.advanceTo(60 * MS);
            assertThat(earlier.await(10, TimeUnit.SECONDS)).isTrue();
            roundTrip(loop);
            assertThat(fired.getCount()).as("not due yet").isEqualTo(1);

            clock.advanceTo(100 * MS - 1);
            roundTrip(loop);
            assertThat(fired.getCount()).as("1 ns before the deadline").isEqualTo(1);

            clock.advanceTo(100 * MS);
            assertThat(fired.await(10, TimeUnit.SECONDS)).isTrue();
            assertThat(firedAt.get()).isEqualTo(100 * MS);
        }
    }

    @Test
    void closeStopsTheThreadAndDropsLaterTasks() throws Exception {
        ClockLoop loop = new ClockLoop("test-clock-loop-close", ExperimentClock.scaled(5));
        loop.schedule(() -> { }, 3_600_000 * MS);   // waiting for a far deadline
        roundTrip(loop);
        assertThat(threadAlive("test-clock-loop-close")).isTrue();
        loop.close();
        assertThat(loop.isShutdown()).isTrue();
        assertThat(loop.isTerminated()).isTrue();
        assertThat(threadAlive("test-clock-loop-close")).as("no thread left").isFalse();
        AtomicBoolean ran = new AtomicBoolean();
        loop.execute(() -> ran.set(true));
        loop.schedule(() -> ran.set(true), 0);
        assertThat(ran).isFalse();
        loop.close();   // idempotent
    }

    @Test
    void closeStopsALoopWaitingOnAManualClock() {
        ClockLoop loop = new ClockLoop("test-clock-loop-close-manual", new ManualClock());
        loop.schedule(() -> { }, 10 * MS);
        loop.close();
        assertThat(loop.isTerminated()).isTrue();
        assertThat(threadAlive("test-clock-loop-close-manual")).isFalse();
    }
}
