package org.ardusim.experiment;

import ch.qos.logback.classic.Logger;
import ch.qos.logback.classic.spi.ILoggingEvent;
import ch.qos.logback.core.UnsynchronizedAppenderBase;
import java.time.Instant;
import java.time.ZoneId;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.List;
import org.slf4j.LoggerFactory;

/**
 * Collects the log lines of one run (every logger at INFO and above, while attached, with the stack trace of a
 * logged exception: the console shows only its first line) for its run.log. Attached to
 * logback's root logger when logback is the SLF4J backend; otherwise collects only what the runner adds itself.
 * Keeps at most {@link #MAX_LINES} lines (then counts the rest).
 *
 * <p>Several runs at once in one JVM ({@code batch --jobs K}) each keep their own lines: {@link #attach()} marks the
 * calling thread (the run's supervisor) as the run's, and every thread it starts, directly or through the threads
 * it started, inherits the mark (an inheritable thread-local). A line logged on a thread of another run is not
 * kept; one logged on a thread of no run (the GUI's event thread, say) is kept by every run attached, as before.
 *
 * <p>The captures are not logback appenders themselves: one {@link Dispatcher}, attached to the root logger once,
 * hands each event to the captures attached at the time. Attaching an appender while another thread logs can leave
 * logback (1.5's {@code COWArrayList}) with a cached appender array that lacks the new one until the next change:
 * with two runs at once, one run.log missed its run's first lines (seen once in CI, 2026-12-24).
 */
final class RunLogCapture {
    static final int MAX_LINES = 200_000;
    private static final DateTimeFormatter TIME = DateTimeFormatter.ofPattern("HH:mm:ss.SSS")
            .withZone(ZoneId.systemDefault());
    /** The run whose threads these are: set on a run's supervisor thread, inherited by the threads it starts. */
    private static final InheritableThreadLocal<RunLogCapture> OWNER = new InheritableThreadLocal<>();
    /** The captures attached now, in the order they attached. */
    private static final java.util.concurrent.CopyOnWriteArrayList<RunLogCapture> ATTACHED =
            new java.util.concurrent.CopyOnWriteArrayList<>();
    private static final Dispatcher DISPATCHER = new Dispatcher();
    private final List<String> lines = new ArrayList<>();
    private long dropped;
    private Thread ownerThread;
    private RunLogCapture previousOwner;
    /** With virtual time, lines are stamped with the experiment's seconds instead of the wall clock's time. */
    private volatile org.ardusim.time.ExperimentClock experimentTime;

    /**
     * From now on, stamps lines with {@code clock}'s experiment time ({@code t=12.345}) instead of the time of day:
     * with virtual time, so that the same run gives the same run.log.
     */
    void stampWith(org.ardusim.time.ExperimentClock clock) {
        experimentTime = clock;
    }

    private String stamp(long wallMillis) {
        org.ardusim.time.ExperimentClock c = experimentTime;
        return c == null ? TIME.format(Instant.ofEpochMilli(wallMillis))
                : String.format(java.util.Locale.ROOT, "t=%.3f", c.nanoTime() / 1e9);
    }

    /** Starts collecting; the calling thread, and every thread it starts from now on, are this run's. */
    void attach() {
        ownerThread = Thread.currentThread();
        previousOwner = OWNER.get();
        OWNER.set(this);
        Dispatcher.ensureAttached();
        ATTACHED.add(this);
    }

    /** Stops collecting; call on the thread that attached. */
    void detach() {
        ATTACHED.remove(this);
        if (ownerThread == Thread.currentThread()) {
            if (previousOwner == null) {
                OWNER.remove();
            } else {
                OWNER.set(previousOwner);
            }
            ownerThread = null;
        }
    }

    /** Keeps {@code e}: it was logged on a thread of this run, or of no run. */
    private void keep(ILoggingEvent e) {
        String line = stamp(e.getTimeStamp()) + " " + e.getLevel() + " "
                + e.getLoggerName() + " - " + e.getFormattedMessage();
        if (e.getThrowableProxy() != null) {
            line = line + System.lineSeparator()   // the console shows one line; run.log keeps the whole trace
                    + ch.qos.logback.classic.spi.ThrowableProxyUtil.asString(e.getThrowableProxy()).stripTrailing();
        }
        synchronized (lines) {
            if (lines.size() < MAX_LINES) {
                lines.add(line);
            } else {
                dropped++;
            }
        }
    }

    /** A line of the runner's own, added directly. */
    void add(String line) {
        synchronized (lines) {
            if (lines.size() < MAX_LINES) {
                lines.add(stamp(System.currentTimeMillis()) + " INFO " + ExperimentRunner.class.getName() + " - " + line);
            } else {
                dropped++;
            }
        }
    }

    List<String> lines() {
        synchronized (lines) {
            List<String> out = new ArrayList<>(lines);
            if (dropped > 0) {
                out.add("... " + dropped + " more lines not kept");
            }
            return out;
        }
    }

    /**
     * The one appender on logback's root logger: gives an event at INFO or above to the run whose thread logged it,
     * or to every run attached when the thread is no run's. Unsynchronised: each capture guards its own lines.
     */
    private static final class Dispatcher extends UnsynchronizedAppenderBase<ILoggingEvent> {
        /**
         * Attaches the dispatcher to the root logger, unless it is there already (and started): once per JVM, or
         * again after logback was reconfigured (which removes and stops every appender).
         */
        static synchronized void ensureAttached() {
            if (!(LoggerFactory.getLogger(org.slf4j.Logger.ROOT_LOGGER_NAME) instanceof Logger root)) {
                return;   // another SLF4J backend: the captures keep only the runner's own lines
            }
            if (DISPATCHER.isStarted() && root.isAttached(DISPATCHER)) {
                return;
            }
            DISPATCHER.setContext(root.getLoggerContext());
            DISPATCHER.setName("ardusim-run-log");
            DISPATCHER.start();
            root.addAppender(DISPATCHER);
        }

        @Override
        protected void append(ILoggingEvent e) {
            if (!e.getLevel().isGreaterOrEqual(ch.qos.logback.classic.Level.INFO)) {
                return;
            }
            RunLogCapture owner = OWNER.get();   // appenders run on the logging thread
            if (owner != null) {
                if (ATTACHED.contains(owner)) {
                    owner.keep(e);
                }
                return;
            }
            for (RunLogCapture c : ATTACHED) {
                c.keep(e);
            }
        }
    }
}
