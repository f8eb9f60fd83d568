package org.ardusim.cli;

import ch.qos.logback.classic.Level;
import ch.qos.logback.classic.Logger;
import ch.qos.logback.classic.filter.ThresholdFilter;
import org.slf4j.LoggerFactory;

/** Quiets the console log to warnings (the INFO lines still reach run.log), so the status line stays readable. */
final class ConsoleLog {
    private ConsoleLog() {
    }

    static void warningsOnly() {
        if (!(LoggerFactory.getLogger(org.slf4j.Logger.ROOT_LOGGER_NAME) instanceof Logger root)) {
            return;
        }
        var console = root.getAppender("CONSOLE");
        if (console != null) {
            ThresholdFilter f = new ThresholdFilter();
            f.setLevel(Level.WARN.toString());
            f.start();
            console.addFilter(f);
        }
    }
}
