package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** MISSION_REQUEST_LIST (43): asks for the number of mission items; answered by MISSION_COUNT. */
public record MissionRequestList(int targetSystem, int targetComponent, int missionType)
        implements MavlinkMessage {
    public static final int ID = 43;
    public static final MessageDef DEF = MessageDef.builder(ID, "MISSION_REQUEST_LIST")
            .u8("target_system").u8("target_component").extensions().u8("mission_type")
            .build(MissionRequestList::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u8(targetSystem).u8(targetComponent).u8(missionType);
    }

    public static MissionRequestList decode(PayloadReader r) {
        return new MissionRequestList(r.u8(), r.u8(), r.u8());
    }
}
