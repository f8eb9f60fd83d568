package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** COMMAND_ACK (77): the result of a command (MAV_RESULT), with progress and an extra result parameter. */
public record CommandAck(int command, int result, int progress, int resultParam2, int targetSystem,
                         int targetComponent)
        implements MavlinkMessage {
    public static final int ID = 77;
    public static final MessageDef DEF = MessageDef.builder(ID, "COMMAND_ACK")
            .u16("command").u8("result").extensions().u8("progress").i32("result_param2").u8("target_system")
            .u8("target_component")
            .build(CommandAck::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u16(command).u8(result).u8(progress).i32(resultParam2).u8(targetSystem).u8(targetComponent);
    }

    public static CommandAck decode(PayloadReader r) {
        return new CommandAck(r.u16(), r.u8(), r.u8(), r.i32(), r.u8(), r.u8());
    }
}
