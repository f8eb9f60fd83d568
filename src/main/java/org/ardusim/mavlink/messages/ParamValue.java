package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** PARAM_VALUE (22): one parameter's name, value, type, index and the component's parameter count. */
public record ParamValue(String paramId, float paramValue, int paramType, int paramCount, int paramIndex)
        implements MavlinkMessage {
    public static final int ID = 22;
    public static final MessageDef DEF = MessageDef.builder(ID, "PARAM_VALUE")
            .chars("param_id", 16).f32("param_value").u8("param_type").u16("param_count").u16("param_index")
            .build(ParamValue::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.f32(paramValue).u16(paramCount).u16(paramIndex).chars(paramId, 16).u8(paramType);
    }

    public static ParamValue decode(PayloadReader r) {
        float paramValue = r.f32();
        int paramCount = r.u16();
        int paramIndex = r.u16();
        String paramId = r.chars(16);
        int paramType = r.u8();
        return new ParamValue(paramId, paramValue, paramType, paramCount, paramIndex);
    }
}
