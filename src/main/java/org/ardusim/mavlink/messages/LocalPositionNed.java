package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** LOCAL_POSITION_NED (32): position (m) and velocity (m/s) in the local north-east-down frame. */
public record LocalPositionNed(long timeBootMs, float x, float y, float z, float vx, float vy, float vz)
        implements MavlinkMessage {
    public static final int ID = 32;
    public static final MessageDef DEF = MessageDef.builder(ID, "LOCAL_POSITION_NED")
            .u32("time_boot_ms").f32("x").f32("y").f32("z").f32("vx").f32("vy").f32("vz")
            .build(LocalPositionNed::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u32(timeBootMs).f32(x).f32(y).f32(z).f32(vx).f32(vy).f32(vz);
    }

    public static LocalPositionNed decode(PayloadReader r) {
        return new LocalPositionNed(r.u32(), r.f32(), r.f32(), r.f32(), r.f32(), r.f32(), r.f32());
    }
}
