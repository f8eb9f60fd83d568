package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** HEARTBEAT (0): the vehicle or GCS is alive; type, autopilot, mode and state. */
public record Heartbeat(int type, int autopilot, int baseMode, long customMode, int systemStatus,
                        int mavlinkVersion)
        implements MavlinkMessage {
    public static final int ID = 0;
    public static final MessageDef DEF = MessageDef.builder(ID, "HEARTBEAT")
            .u8("type").u8("autopilot").u8("base_mode").u32("custom_mode").u8("system_status")
            .u8("mavlink_version")
            .build(Heartbeat::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u32(customMode).u8(type).u8(autopilot).u8(baseMode).u8(systemStatus).u8(mavlinkVersion);
    }

    public static Heartbeat decode(PayloadReader r) {
        long customMode = r.u32();
        int type = r.u8();
        int autopilot = r.u8();
        int baseMode = r.u8();
        int systemStatus = r.u8();
        int mavlinkVersion = r.u8();
        return new Heartbeat(type, autopilot, baseMode, customMode, systemStatus, mavlinkVersion);
    }
}
