package org.ardusim.gui;

import ch.qos.logback.classic.Logger;
import ch.qos.logback.classic.LoggerContext;
import ch.qos.logback.classic.spi.ILoggingEvent;
import ch.qos.logback.core.AppenderBase;
import java.util.List;
import java.util.OptionalInt;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.atomic.AtomicLong;
import org.slf4j.LoggerFactory;

/**
 * A Logback appender that hands log events to the {@link LogPane}: it only puts them in a bounded queue (never
 * blocks or touches Swing on the logging thread; when the pane falls behind by {@value #CAPACITY} events, the
 * newest are dropped and counted), and the pane drains the queue on the event thread at a bounded rate.
 */
public final class GuiLogAppender extends AppenderBase<ILoggingEvent> {
    static final int CAPACITY = 20_000;
    private final BlockingQueue<LogEntry> queue = new ArrayBlockingQueue<>(CAPACITY);
    private final AtomicLong dropped = new AtomicLong();

    /** An appender attached to the root logger (started), so the pane sees every log line. */
    public static GuiLogAppender attachToRoot() {
        GuiLogAppender a = new GuiLogAppender();
        if (LoggerFactory.getILoggerFactory() instanceof LoggerContext ctx) {
            a.setContext(ctx);
            a.setName("ardusim-gui");
            a.start();
            ctx.getLogger(org.slf4j.Logger.ROOT_LOGGER_NAME).addAppender(a);
        } else {
            a.start();
        }
        return a;
    }

    /** Removes this appender from the root logger. */
    public void detach() {
        if (LoggerFactory.getILoggerFactory() instanceof LoggerContext ctx) {
            Logger root = ctx.getLogger(org.slf4j.Logger.ROOT_LOGGER_NAME);
            root.detachAppender(this);
        }
        stop();
    }

    @Override
    protected void append(ILoggingEvent e) {
        String uav = e.getMDCPropertyMap() == null ? null : e.getMDCPropertyMap().get("uav");
        OptionalInt id = OptionalInt.empty();
        if (uav != null) {
            try {
                id = OptionalInt.of(Integer.parseInt(uav.trim()));
            } catch (NumberFormatException ignored) {
                // not a number: fall back to the message
            }
        }
        String message = e.getFormattedMessage() == null ? "" : e.getFormattedMessage();
        if (id.isEmpty()) {
            id = LogEntry.uavOf(message);
        }
        publish(new LogEntry(e.getTimeStamp(), e.getLevel().toString(), e.getLoggerName(), message, id));
    }

    /** Adds a line from elsewhere (e.g. an {@code ExperimentListener.logLine}); any thread, never blocks. */
    public void publish(LogEntry entry) {
        if (!queue.offer(entry)) {
            dropped.incrementAndGet();
        }
    }

    /** Moves the queued lines into {@code into}. */
    int drainTo(List<LogEntry> into) {
        return queue.drainTo(into);
    }

    /** Lines dropped because the pane fell behind. */
    public long dropped() {
        return dropped.get();
    }
}
