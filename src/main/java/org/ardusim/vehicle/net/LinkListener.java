package org.ardusim.vehicle.net;

import org.ardusim.mavlink.MavlinkMessage;

/** What the selector thread tells a vehicle. Called on the selector thread: post, never block, never throw. */
public interface LinkListener {
    void connected(Connection c);

    void received(Connection c, MavlinkMessage m);

    void disconnected(Connection c);

    /** Whether messages with this id are worth decoding (others are skipped cheaply). */
    boolean wants(int msgId);

    int sysId();
}
