package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** PARAM_REQUEST_LIST (21): asks for every parameter of a component. */
public record ParamRequestList(int targetSystem, int targetComponent)
        implements MavlinkMessage {
    public static final int ID = 21;
    public static final MessageDef DEF = MessageDef.builder(ID, "PARAM_REQUEST_LIST")
            .u8("target_system").u8("target_component")
            .build(ParamRequestList::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u8(targetSystem).u8(targetComponent);
    }

    public static ParamRequestList decode(PayloadReader r) {
        return new ParamRequestList(r.u8(), r.u8());
    }
}
