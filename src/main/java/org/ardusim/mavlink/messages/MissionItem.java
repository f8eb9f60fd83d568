package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** MISSION_ITEM (39): one mission item with float coordinates (deprecated in favour of MISSION_ITEM_INT). */
public record MissionItem(int targetSystem, int targetComponent, int seq, int frame, int command, int current,
                          int autocontinue, float param1, float param2, float param3, float param4, float x,
                          float y, float z, int missionType)
        implements MavlinkMessage {
    public static final int ID = 39;
    public static final MessageDef DEF = MessageDef.builder(ID, "MISSION_ITEM")
            .u8("target_system").u8("target_component").u16("seq").u8("frame").u16("command").u8("current")
            .u8("autocontinue").f32("param1").f32("param2").f32("param3").f32("param4").f32("x").f32("y")
            .f32("z").extensions().u8("mission_type")
            .build(MissionItem::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.f32(param1).f32(param2).f32(param3).f32(param4).f32(x).f32(y).f32(z).u16(seq).u16(command)
                .u8(targetSystem).u8(targetComponent).u8(frame).u8(current).u8(autocontinue).u8(missionType);
    }

    public static MissionItem decode(PayloadReader r) {
        float param1 = r.f32();
        float param2 = r.f32();
        float param3 = r.f32();
        float param4 = r.f32();
        float x = r.f32();
        float y = r.f32();
        float z = r.f32();
        int seq = r.u16();
        int command = r.u16();
        int targetSystem = r.u8();
        int targetComponent = r.u8();
        int frame = r.u8();
        int current = r.u8();
        int autocontinue = r.u8();
        int missionType = r.u8();
        return new MissionItem(targetSystem, targetComponent, seq, frame, command, current, autocontinue,
                param1, param2, param3, param4, x, y, z, missionType);
    }
}
