package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** MISSION_ACK (47): ends a mission transfer with its result (MAV_MISSION_RESULT). */
public record MissionAck(int targetSystem, int targetComponent, int type, int missionType)
        implements MavlinkMessage {
    public static final int ID = 47;
    public static final MessageDef DEF = MessageDef.builder(ID, "MISSION_ACK")
            .u8("target_system").u8("target_component").u8("type").extensions().u8("mission_type")
            .build(MissionAck::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u8(targetSystem).u8(targetComponent).u8(type).u8(missionType);
    }

    public static MissionAck decode(PayloadReader r) {
        return new MissionAck(r.u8(), r.u8(), r.u8(), r.u8());
    }
}
