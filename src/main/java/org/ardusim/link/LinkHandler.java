package org.ardusim.link;

import java.nio.ByteBuffer;

/**
 * Receives a link's events, always on the link's loop. Implementations are short and never block; an
 * exception thrown here is logged by the link and otherwise ignored.
 */
public interface LinkHandler {
    /** The transport is up (TCP connected, port opened); may be called again after a reconnection. */
    void onConnected();

    /** Bytes arrived, between the buffer's position and limit; valid only during the call: consume them. */
    void onBytes(ByteBuffer data);

    /** The transport went down; a reconnecting link will try again and call {@link #onConnected} when up. */
    void onDisconnected(String reason);
}
