package org.ardusim.experiment;

/**
 * An experiment could not start: a bad configuration value, a missing or malformed mission file, a port in use,
 * vehicles that did not answer. The message is one line for the user ({@code missions/ten/uav-03.waypoints:4:
 * expected 12 tab-separated fields, got 11}); no results folder was written.
 */
public final class ExperimentException extends Exception {
    private static final long serialVersionUID = 1L;

    public ExperimentException(String message) {
        super(message);
    }

    public ExperimentException(String message, Throwable cause) {
        super(message, cause);
    }
}
