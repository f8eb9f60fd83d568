package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** PARAM_SET (23): sets a parameter; the component answers with PARAM_VALUE. */
public record ParamSet(int targetSystem, int targetComponent, String paramId, float paramValue, int paramType)
        implements MavlinkMessage {
    public static final int ID = 23;
    public static final MessageDef DEF = MessageDef.builder(ID, "PARAM_SET")
            .u8("target_system").u8("target_component").chars("param_id", 16).f32("param_value")
            .u8("param_type")
            .build(ParamSet::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.f32(paramValue).u8(targetSystem).u8(targetComponent).chars(paramId, 16).u8(paramType);
    }

    public static ParamSet decode(PayloadReader r) {
        float paramValue = r.f32();
        int targetSystem = r.u8();
        int targetComponent = r.u8();
        String paramId = r.chars(16);
        int paramType = r.u8();
        return new ParamSet(targetSystem, targetComponent, paramId, paramValue, paramType);
    }
}
