package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** MISSION_ITEM_REACHED (46): a mission item has been reached. */
public record MissionItemReached(int seq)
        implements MavlinkMessage {
    public static final int ID = 46;
    public static final MessageDef DEF = MessageDef.builder(ID, "MISSION_ITEM_REACHED")
            .u16("seq")
            .build(MissionItemReached::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u16(seq);
    }

    public static MissionItemReached decode(PayloadReader r) {
        return new MissionItemReached(r.u16());
    }
}
