package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** SET_MODE (11): asks a system to change mode (base mode flags and autopilot custom mode). */
public record SetMode(int targetSystem, int baseMode, long customMode)
        implements MavlinkMessage {
    public static final int ID = 11;
    public static final MessageDef DEF = MessageDef.builder(ID, "SET_MODE")
            .u8("target_system").u8("base_mode").u32("custom_mode")
            .build(SetMode::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u32(customMode).u8(targetSystem).u8(baseMode);
    }

    public static SetMode decode(PayloadReader r) {
        long customMode = r.u32();
        int targetSystem = r.u8();
        int baseMode = r.u8();
        return new SetMode(targetSystem, baseMode, customMode);
    }
}
