package org.ardusim.experiment;

import ch.qos.logback.classic.Logger;
import ch.qos.logback.classic.spi.ILoggingEvent;
import ch.qos.logback.core.AppenderBase;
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
 */
final class RunLogCapture extends AppenderBase<ILoggingEvent> {
    static final int MAX_LINES = 200_000;
    private static final DateTimeFormatter TIME = DateTimeFormatter.ofPattern("HH:mm:ss.SSS")
            .withZone(ZoneId.systemDefault());
    private final List<String> lines = new ArrayList<>();
    private long dropped;
    private Logger root;

    void attach() {
        if (LoggerFactory.getLogger(org.slf4j.Logger.ROOT_LOGGER_NAME) instanceof Logger r) {
            setContext(r.getLoggerContext());
            setName("ardusim-run-log");
            start();
            r.addAppender(this);
            root = r;
        }
    }

    void detach() {
        if (root != null) {
            root.detachAppender(this);
            stop();
            root = null;
        }
    }

    @Override
    protected void append(ILoggingEvent e) {
        if (!e.getLevel().isGreaterOrEqual(ch.qos.logback.classic.Level.INFO)) {
            return;
        }
        String line = TIME.format(Instant.ofEpochMilli(e.getTimeStamp())) + " " + e.getLevel() + " "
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
                lines.add(TIME.format(Instant.now()) + " INFO " + ExperimentRunner.class.getName() + " - " + line);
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
}
