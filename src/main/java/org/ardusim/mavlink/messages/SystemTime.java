package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** SYSTEM_TIME (2): Unix time (us) and time since boot (ms) of the sender's clock. */
public record SystemTime(long timeUnixUsec, long timeBootMs)
        implements MavlinkMessage {
    public static final int ID = 2;
    public static final MessageDef DEF = MessageDef.builder(ID, "SYSTEM_TIME")
            .u64("time_unix_usec").u32("time_boot_ms")
            .build(SystemTime::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u64(timeUnixUsec).u32(timeBootMs);
    }

    public static SystemTime decode(PayloadReader r) {
        return new SystemTime(r.u64(), r.u32());
    }
}
