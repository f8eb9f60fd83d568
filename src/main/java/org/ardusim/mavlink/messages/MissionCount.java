package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** MISSION_COUNT (44): the number of mission items a transfer carries. */
public record MissionCount(int targetSystem, int targetComponent, int count, int missionType)
        implements MavlinkMessage {
    public static final int ID = 44;
    public static final MessageDef DEF = MessageDef.builder(ID, "MISSION_COUNT")
            .u8("target_system").u8("target_component").u16("count").extensions().u8("mission_type")
            .build(MissionCount::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u16(count).u8(targetSystem).u8(targetComponent).u8(missionType);
    }

    public static MissionCount decode(PayloadReader r) {
        int count = r.u16();
        int targetSystem = r.u8();
        int targetComponent = r.u8();
        int missionType = r.u8();
        return new MissionCount(targetSystem, targetComponent, count, missionType);
    }
}
