package org.ardusim.experiment.remote;

import java.util.List;
import java.util.OptionalInt;

/**
 * The PC companion's end of the control channel: hears the UAVs' status beacons, keeps the last one of each, and
 * sends them commands (to all, or to one), resending each until it is acknowledged. Datagrams that are not
 * authenticated with the key (another program's, or a companion with another key) are counted and ignored.
 * Threads: one receiver ({@code companion-receive}) and one resender ({@code companion-resend}); {@link #close}
 * stops both.
 */
public final class CompanionStation implements AutoCloseable {

    /** Binds the control port and starts its threads; an UncheckedIOException naming the port when it cannot. */
    public CompanionStation(ControlConfig config) {
        throw new UnsupportedOperationException("skeleton");
    }

    /** The UAVs heard so far, sorted by id (a UAV stays listed; see {@link HeardUav#secondsSinceSeen}). */
    public List<HeardUav> uavs() {
        throw new UnsupportedOperationException("skeleton");
    }

    /** Grows whenever {@link #uavs()} changes (a status arrived): for views that repaint on change. */
    public long version() {
        throw new UnsupportedOperationException("skeleton");
    }

    /**
     * Sends {@code command} to UAV {@code target}, or to every UAV heard when empty. SETUP names the swarm: every
     * UAV heard in the last {@link #SWARM_WINDOW_S} seconds, with its last position.
     *
     * @throws IllegalStateException when no UAV is heard (nothing to send to), or the target is not heard
     */
    public CommandTicket send(ControlCommand command, OptionalInt target) {
        throw new UnsupportedOperationException("skeleton");
    }

    /** Seconds a UAV must have been heard within to be part of the swarm a SETUP names. */
    public static final double SWARM_WINDOW_S = 5;

    /** Datagrams on the port that were not ours or failed authentication. */
    public long rejectedDatagrams() {
        throw new UnsupportedOperationException("skeleton");
    }

    @Override
    public void close() {
        throw new UnsupportedOperationException("skeleton");
    }
}
