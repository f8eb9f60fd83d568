package org.ardusim.copter;

import java.util.Objects;

/**
 * What a command came to: a {@link Status} and a reason a person can read. {@link #toString()} gives the
 * line a log shows, e.g. {@code DENIED: PreArm: GPS not ready}. Expected failures are results, never
 * exceptions; {@link #ok()} is the boolean the paper's API returns.
 */
public record CommandResult(Status status, String message) {
    /** Outcome classes, after MAVSDK's and MAVLink's MAV_RESULT. */
    public enum Status {
        /** Done (ACK ACCEPTED, value echoed, condition reached). */
        SUCCESS,
        /** The vehicle refused (MAV_RESULT_DENIED), or a local precondition failed (e.g. moveTo outside GUIDED). */
        DENIED,
        /** The vehicle is busy (MAV_RESULT_TEMPORARILY_REJECTED); trying again later may work. */
        BUSY,
        /** The vehicle does not know the command (MAV_RESULT_UNSUPPORTED, unsupported mission frame). */
        UNSUPPORTED,
        /** The vehicle tried and failed (MAV_RESULT_FAILED, mission rejected, value not kept, left the mode). */
        FAILED,
        /** No answer after every retry, or a motion did not complete in time. */
        TIMEOUT,
        /** The link to the vehicle is down (lost heartbeats, socket closed, never connected). */
        LINK_LOST,
        /** The Controller was closed, or the waiting thread was interrupted. */
        CANCELLED,
        /** The request itself was malformed (bad argument), nothing was sent. */
        INVALID
    }

    private static final CommandResult SUCCESS_RESULT = new CommandResult(Status.SUCCESS, "done");

    public CommandResult {
        Objects.requireNonNull(status, "status");
        message = message == null ? "" : message;
    }

    /** True only for {@link Status#SUCCESS}. */
    public boolean ok() {
        return status == Status.SUCCESS;
    }

    public static CommandResult success() {
        return SUCCESS_RESULT;
    }

    public static CommandResult success(String message) {
        return new CommandResult(Status.SUCCESS, message);
    }

    public static CommandResult of(Status status, String message) {
        return new CommandResult(status, message);
    }

    /** The same status with a prefix naming the operation: {@code arm: DENIED: ...} stays greppable. */
    public CommandResult withContext(String context) {
        return new CommandResult(status, context + ": " + message);
    }

    @Override
    public String toString() {
        return message.isEmpty() ? status.name() : status.name() + ": " + message;
    }
}
