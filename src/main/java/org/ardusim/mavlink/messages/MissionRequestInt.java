package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** MISSION_REQUEST_INT (51): asks for the mission item with a sequence number as MISSION_ITEM_INT. */
public record MissionRequestInt(int targetSystem, int targetComponent, int seq, int missionType)
        implements MavlinkMessage {
    public static final int ID = 51;
    public static final MessageDef DEF = MessageDef.builder(ID, "MISSION_REQUEST_INT")
            .u8("target_system").u8("target_component").u16("seq").extensions().u8("mission_type")
            .build(MissionRequestInt::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u16(seq).u8(targetSystem).u8(targetComponent).u8(missionType);
    }

    public static MissionRequestInt decode(PayloadReader r) {
        int seq = r.u16();
        int targetSystem = r.u8();
        int targetComponent = r.u8();
        int missionType = r.u8();
        return new MissionRequestInt(targetSystem, targetComponent, seq, missionType);
    }
}
