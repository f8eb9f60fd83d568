package org.ardusim.mavlink;

import java.util.ArrayList;
import java.util.Collection;
import java.util.Collections;
import java.util.List;

/** Immutable set of known message definitions, looked up by id in constant time. */
public final class MessageRegistry {
    private final MessageDef[] byId;
    private final List<MessageDef> all;

    private MessageRegistry(Collection<MessageDef> defs) {
        int max = 0;
        for (MessageDef d : defs) {
            max = Math.max(max, d.id());
        }
        byId = new MessageDef[max + 1];
        for (MessageDef d : defs) {
            if (byId[d.id()] != null) {
                throw new IllegalArgumentException("two definitions for message id " + d.id());
            }
            byId[d.id()] = d;
        }
        all = Collections.unmodifiableList(new ArrayList<>(defs));
    }

    public static MessageRegistry of(Collection<MessageDef> defs) {
        return new MessageRegistry(defs);
    }

    /** The definitions of every message in {@code org.ardusim.mavlink.messages}. */
    public static MessageRegistry standard() {
        return StandardMessages.REGISTRY;
    }

    /** The definition for {@code id}, or null when the id is unknown. */
    public MessageDef get(int id) {
        return id >= 0 && id < byId.length ? byId[id] : null;
    }

    public List<MessageDef> all() {
        return all;
    }
}
