package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** COMMAND_INT (75): a MAV_CMD with integer coordinates (degE7) and its frame. */
public record CommandInt(int targetSystem, int targetComponent, int frame, int command, int current,
                         int autocontinue, float param1, float param2, float param3, float param4, int x,
                         int y, float z)
        implements MavlinkMessage {
    public static final int ID = 75;
    public static final MessageDef DEF = MessageDef.builder(ID, "COMMAND_INT")
            .u8("target_system").u8("target_component").u8("frame").u16("command").u8("current")
            .u8("autocontinue").f32("param1").f32("param2").f32("param3").f32("param4").i32("x").i32("y")
            .f32("z")
            .build(CommandInt::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.f32(param1).f32(param2).f32(param3).f32(param4).i32(x).i32(y).f32(z).u16(command)
                .u8(targetSystem).u8(targetComponent).u8(frame).u8(current).u8(autocontinue);
    }

    public static CommandInt decode(PayloadReader r) {
        float param1 = r.f32();
        float param2 = r.f32();
        float param3 = r.f32();
        float param4 = r.f32();
        int x = r.i32();
        int y = r.i32();
        float z = r.f32();
        int command = r.u16();
        int targetSystem = r.u8();
        int targetComponent = r.u8();
        int frame = r.u8();
        int current = r.u8();
        int autocontinue = r.u8();
        return new CommandInt(targetSystem, targetComponent, frame, command, current, autocontinue, param1,
                param2, param3, param4, x, y, z);
    }
}
