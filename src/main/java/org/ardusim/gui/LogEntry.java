package org.ardusim.gui;

import java.util.Objects;
import java.util.OptionalInt;

/**
 * One line of the log pane.
 *
 * @param timeMillis wall-clock time of the event
 * @param level      TRACE, DEBUG, INFO, WARN or ERROR (as Logback names them)
 * @param logger     logger name
 * @param message    the formatted message
 * @param uavId      the UAV it is about, when known (MDC key {@code uav}, or a message starting {@code UAV 3:})
 */
public record LogEntry(long timeMillis, String level, String logger, String message, OptionalInt uavId) {

    public LogEntry {
        Objects.requireNonNull(level, "level");
        Objects.requireNonNull(logger, "logger");
        Objects.requireNonNull(message, "message");
        Objects.requireNonNull(uavId, "uavId");
    }

    /** Level as a number for thresholds: TRACE 0 .. ERROR 4 (unknown names count as INFO). */
    public int severity() {
        return switch (level) {
            case "TRACE" -> 0;
            case "DEBUG" -> 1;
            case "WARN" -> 3;
            case "ERROR" -> 4;
            default -> 2;
        };
    }

    /** The UAV a message is about: {@code UAV 3: ...} (the project's message style) gives 3. */
    public static OptionalInt uavOf(String message) {
        if (message.startsWith("UAV ")) {
            int i = 4;
            while (i < message.length() && Character.isDigit(message.charAt(i))) {
                i++;
            }
            if (i > 4 && i - 4 < 7) {
                return OptionalInt.of(Integer.parseInt(message.substring(4, i)));
            }
        }
        return OptionalInt.empty();
    }
}
