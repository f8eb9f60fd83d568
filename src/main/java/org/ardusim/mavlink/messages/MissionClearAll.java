package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** MISSION_CLEAR_ALL (45): deletes every mission item. */
public record MissionClearAll(int targetSystem, int targetComponent, int missionType)
        implements MavlinkMessage {
    public static final int ID = 45;
    public static final MessageDef DEF = MessageDef.builder(ID, "MISSION_CLEAR_ALL")
            .u8("target_system").u8("target_component").extensions().u8("mission_type")
            .build(MissionClearAll::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u8(targetSystem).u8(targetComponent).u8(missionType);
    }

    public static MissionClearAll decode(PayloadReader r) {
        return new MissionClearAll(r.u8(), r.u8(), r.u8());
    }
}
