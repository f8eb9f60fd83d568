package org.ardusim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.concurrent.CyclicBarrier;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.slf4j.LoggerFactory;

/**
 * run.log keeps the stack trace of a logged exception (the console shows one line of it), and only its own run's
 * lines when runs share the JVM.
 */
class RunLogCaptureTest {
    @Test
    void aLoggedExceptionKeepsItsStackTraceInTheRunLog() {
        RunLogCapture capture = new RunLogCapture();
        capture.attach();
        try {
            LoggerFactory.getLogger("org.ardusim.test").warn("protocol {} failed", "followme",
                    new IllegalStateException("setup failed"));
        } finally {
            capture.detach();
        }
        String log = String.join("\n", capture.lines());
        assertThat(log).contains("WARN org.ardusim.test - protocol followme failed")
                .contains("java.lang.IllegalStateException: setup failed").contains("\tat org.ardusim.experiment");
    }

    @Test
    void twoRunsAtOnceEachKeepTheLinesOfTheirOwnThreadsOnly() throws Exception {
        RunLogCapture[] captures = {new RunLogCapture(), new RunLogCapture()};
        CyclicBarrier bothAttached = new CyclicBarrier(2);
        CyclicBarrier bothLogged = new CyclicBarrier(2);
        Thread[] supervisors = new Thread[2];
        for (int i = 0; i < 2; i++) {
            int run = i;
            supervisors[i] = new Thread(() -> {
                captures[run].attach();
                try {
                    bothAttached.await(10, TimeUnit.SECONDS);
                    // a thread the run starts (as its fleet, link loop and protocol threads) logs for the run
                    Thread worker = new Thread(() -> LoggerFactory.getLogger("org.ardusim.test")
                            .warn("run {} from its worker", run), "worker-" + run);
                    worker.start();
                    worker.join();
                    LoggerFactory.getLogger("org.ardusim.test").warn("run {} from its supervisor", run);
                    bothLogged.await(10, TimeUnit.SECONDS);
                } catch (Exception e) {
                    throw new IllegalStateException(e);
                } finally {
                    captures[run].detach();
                }
            }, "supervisor-" + i);
            supervisors[i].start();
        }
        for (Thread t : supervisors) {
            t.join(10_000);
            assertThat(t.isAlive()).isFalse();
        }
        for (int i = 0; i < 2; i++) {
            List<String> lines = captures[i].lines();
            assertThat(lines).as("run %d", i).hasSize(2);
            assertThat(lines.get(0)).endsWith("run " + i + " from its worker");
            assertThat(lines.get(1)).endsWith("run " + i + " from its supervisor");
        }
    }
}
