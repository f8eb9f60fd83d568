package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** MISSION_CURRENT (42): the sequence number of the current mission item. */
public record MissionCurrent(int seq, int total, int missionState, int missionMode)
        implements MavlinkMessage {
    public static final int ID = 42;
    public static final MessageDef DEF = MessageDef.builder(ID, "MISSION_CURRENT")
            .u16("seq").extensions().u16("total").u8("mission_state").u8("mission_mode")
            .build(MissionCurrent::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u16(seq).u16(total).u8(missionState).u8(missionMode);
    }

    public static MissionCurrent decode(PayloadReader r) {
        return new MissionCurrent(r.u16(), r.u16(), r.u8(), r.u8());
    }
}
