package org.ardusim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.concurrent.CyclicBarrier;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import ch.qos.logback.classic.Level;
import ch.qos.logback.classic.Logger;
import ch.qos.logback.classic.spi.ILoggingEvent;
import ch.qos.logback.core.Appender;
import ch.qos.logback.core.filter.Filter;
import ch.qos.logback.core.spi.FilterReply;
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

    /**
     * A run that attaches while another run logs without a pause (two jobs of a batch) keeps its own first line,
     * every time: with the captures as appenders attached one by one, logback's cached appender array could miss
     * the new one (a run.log without its fleet's line, once in CI).
     */
    @Test
    void aRunAttachingWhileAnotherLogsKeepsItsFirstLineEveryTime() throws Exception {
        Logger busy = (Logger) LoggerFactory.getLogger("org.ardusim.test.busy");
        Logger mark = (Logger) LoggerFactory.getLogger("org.ardusim.test.mark");
        Logger root = (Logger) LoggerFactory.getLogger(org.slf4j.Logger.ROOT_LOGGER_NAME);
        Appender<ILoggingEvent> console = root.getAppender("CONSOLE");
        List<Filter<ILoggingEvent>> filtersBefore = console == null ? List.of() : console.getCopyOfAttachedFiltersList();
        if (console != null) {   // these INFO lines are for the captures, not for the test's console
            console.addFilter(new Filter<>() {
                @Override
                public FilterReply decide(ILoggingEvent e) {
                    return e.getLoggerName().startsWith("org.ardusim.test.") && !e.getLevel().isGreaterOrEqual(
                            Level.WARN) ? FilterReply.DENY : FilterReply.NEUTRAL;
                }
            });
        }
        busy.setLevel(Level.INFO);
        mark.setLevel(Level.INFO);
        RunLogCapture other = new RunLogCapture();
        AtomicBoolean stop = new AtomicBoolean();
        CyclicBarrier started = new CyclicBarrier(2);
        Thread otherRun = new Thread(() -> {
            other.attach();
            try {
                started.await(10, TimeUnit.SECONDS);
                while (!stop.get()) {
                    busy.info("the other run's line");
                }
            } catch (Exception e) {
                throw new IllegalStateException(e);
            } finally {
                other.detach();
            }
        }, "other-run");
        int missed = 0;
        int rounds = 20_000;
        try {
            otherRun.start();
            started.await(10, TimeUnit.SECONDS);
            for (int i = 0; i < rounds; i++) {
                RunLogCapture c = new RunLogCapture();
                c.attach();
                try {
                    mark.info("first line");
                } finally {
                    c.detach();
                }
                if (c.lines().size() != 1) {
                    missed++;
                }
            }
        } finally {
            stop.set(true);
            otherRun.join(10_000);
            busy.setLevel(null);
            mark.setLevel(null);
            if (console != null) {
                console.clearAllFilters();
                filtersBefore.forEach(console::addFilter);
            }
        }
        assertThat(missed).as("runs of %d whose capture missed the first line (or had another's)", rounds).isZero();
        assertThat(other.lines()).isNotEmpty().allMatch(l -> l.endsWith("the other run's line"));
    }
}
