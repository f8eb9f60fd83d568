package org.ardusim.mavlink;

import java.util.List;
import org.ardusim.mavlink.messages.GlobalPositionInt;
import org.ardusim.mavlink.messages.Heartbeat;

/** The list of every message definition in {@code messages}; add a new message here. */
final class StandardMessages {
    static final MessageRegistry REGISTRY = MessageRegistry.of(List.of(
            Heartbeat.DEF,
            GlobalPositionInt.DEF));

    private StandardMessages() {
    }
}
