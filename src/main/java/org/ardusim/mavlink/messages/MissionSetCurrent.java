package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** MISSION_SET_CURRENT (41): makes a mission item the current one. */
public record MissionSetCurrent(int targetSystem, int targetComponent, int seq)
        implements MavlinkMessage {
    public static final int ID = 41;
    public static final MessageDef DEF = MessageDef.builder(ID, "MISSION_SET_CURRENT")
            .u8("target_system").u8("target_component").u16("seq")
            .build(MissionSetCurrent::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u16(seq).u8(targetSystem).u8(targetComponent);
    }

    public static MissionSetCurrent decode(PayloadReader r) {
        int seq = r.u16();
        int targetSystem = r.u8();
        int targetComponent = r.u8();
        return new MissionSetCurrent(targetSystem, targetComponent, seq);
    }
}
