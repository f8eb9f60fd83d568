package org.ardusim.cli;

import ch.qos.logback.classic.pattern.ThrowableHandlingConverter;
import ch.qos.logback.classic.spi.ILoggingEvent;
import ch.qos.logback.classic.spi.IThrowableProxy;

/**
 * The console's rendering of a logged exception: one line, {@code  (IllegalStateException: what went wrong)},
 * never a stack trace (run.log keeps the trace). Named {@code %oneLineEx} in logback.xml; being a throwable
 * converter in the pattern, it stops logback from appending the full trace itself.
 */
public final class OneLineThrowable extends ThrowableHandlingConverter {
    @Override
    public String convert(ILoggingEvent event) {
        IThrowableProxy t = event.getThrowableProxy();
        if (t == null) {
            return "";
        }
        String name = t.getClassName();
        String simple = name.substring(name.lastIndexOf('.') + 1);
        String message = t.getMessage();
        String first = message == null || message.isBlank() ? "" : ": " + message.lines().findFirst().orElse("");
        return " (" + simple + first + ")";
    }
}
