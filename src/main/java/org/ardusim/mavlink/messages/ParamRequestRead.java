package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** PARAM_REQUEST_READ (20): asks for one parameter's value, by name or by index. */
public record ParamRequestRead(int targetSystem, int targetComponent, String paramId, int paramIndex)
        implements MavlinkMessage {
    public static final int ID = 20;
    public static final MessageDef DEF = MessageDef.builder(ID, "PARAM_REQUEST_READ")
            .u8("target_system").u8("target_component").chars("param_id", 16).i16("param_index")
            .build(ParamRequestRead::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.i16(paramIndex).u8(targetSystem).u8(targetComponent).chars(paramId, 16);
    }

    public static ParamRequestRead decode(PayloadReader r) {
        int paramIndex = r.i16();
        int targetSystem = r.u8();
        int targetComponent = r.u8();
        String paramId = r.chars(16);
        return new ParamRequestRead(targetSystem, targetComponent, paramId, paramIndex);
    }
}
