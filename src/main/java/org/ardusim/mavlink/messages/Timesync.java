package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** TIMESYNC (111): time synchronisation: a request (tc1 = 0) or a reply, in ns. */
public record Timesync(long tc1, long ts1, int targetSystem, int targetComponent)
        implements MavlinkMessage {
    public static final int ID = 111;
    public static final MessageDef DEF = MessageDef.builder(ID, "TIMESYNC")
            .i64("tc1").i64("ts1").extensions().u8("target_system").u8("target_component")
            .build(Timesync::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.i64(tc1).i64(ts1).u8(targetSystem).u8(targetComponent);
    }

    public static Timesync decode(PayloadReader r) {
        return new Timesync(r.i64(), r.i64(), r.u8(), r.u8());
    }
}
