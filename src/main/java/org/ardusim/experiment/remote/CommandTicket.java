package org.ardusim.experiment.remote;

import java.time.Duration;
import java.util.Map;
import java.util.Set;

/**
 * One command the companion sent, resent until every target acknowledged it (its status names the command) or
 * the resend window ended.
 */
public interface CommandTicket {
    ControlCommand command();

    /** The command's sequence number in the companion's session. */
    long seq();

    /** The UAV ids expected to acknowledge (all heard ones, or the one targeted). */
    Set<Integer> targets();

    /** UAV id → its acknowledgement text, for those that acknowledged so far. */
    Map<Integer, String> acknowledged();

    /** Whether every target acknowledged. */
    boolean complete();

    /** Waits until {@link #complete()} or the timeout; returns {@link #complete()}. */
    boolean awaitComplete(Duration timeout) throws InterruptedException;
}
