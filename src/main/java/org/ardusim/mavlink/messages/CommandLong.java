package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** COMMAND_LONG (76): a MAV_CMD with seven float parameters. */
public record CommandLong(int targetSystem, int targetComponent, int command, int confirmation, float param1,
                          float param2, float param3, float param4, float param5, float param6, float param7)
        implements MavlinkMessage {
    public static final int ID = 76;
    public static final MessageDef DEF = MessageDef.builder(ID, "COMMAND_LONG")
            .u8("target_system").u8("target_component").u16("command").u8("confirmation").f32("param1")
            .f32("param2").f32("param3").f32("param4").f32("param5").f32("param6").f32("param7")
            .build(CommandLong::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.f32(param1).f32(param2).f32(param3).f32(param4).f32(param5).f32(param6).f32(param7)
                .u16(command).u8(targetSystem).u8(targetComponent).u8(confirmation);
    }

    public static CommandLong decode(PayloadReader r) {
        float param1 = r.f32();
        float param2 = r.f32();
        float param3 = r.f32();
        float param4 = r.f32();
        float param5 = r.f32();
        float param6 = r.f32();
        float param7 = r.f32();
        int command = r.u16();
        int targetSystem = r.u8();
        int targetComponent = r.u8();
        int confirmation = r.u8();
        return new CommandLong(targetSystem, targetComponent, command, confirmation, param1, param2, param3,
                param4, param5, param6, param7);
    }
}
