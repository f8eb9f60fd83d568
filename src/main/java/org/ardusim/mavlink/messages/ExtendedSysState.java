package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** EXTENDED_SYS_STATE (245): VTOL state and landed state (MAV_LANDED_STATE). */
public record ExtendedSysState(int vtolState, int landedState)
        implements MavlinkMessage {
    public static final int ID = 245;
    public static final MessageDef DEF = MessageDef.builder(ID, "EXTENDED_SYS_STATE")
            .u8("vtol_state").u8("landed_state")
            .build(ExtendedSysState::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u8(vtolState).u8(landedState);
    }

    public static ExtendedSysState decode(PayloadReader r) {
        return new ExtendedSysState(r.u8(), r.u8());
    }
}
