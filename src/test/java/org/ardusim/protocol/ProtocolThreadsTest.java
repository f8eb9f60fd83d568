package org.ardusim.protocol;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.time.Duration;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;

class ProtocolThreadsTest {

    @Test
    void stopAllInterruptsSleepingThreadsAndJoinsThem() throws Exception {
        ProtocolThreads threads = new ProtocolThreads();
        Clock clock = Clock.system(1);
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
    void aSpedUpClockSleepsLessWallTime() throws Exception {
        Clock clock = Clock.system(50);
        long wall0 = System.nanoTime();
        long t0 = clock.nanoTime();
        clock.sleep(Duration.ofSeconds(1));
        assertThat(clock.nanoTime() - t0).isGreaterThanOrEqualTo(1_000_000_000L);
        assertThat(System.nanoTime() - wall0).as("1 s at ×50 is 20 ms of wall time, well under 1 s")
                .isLessThan(900_000_000L);
    }
}
