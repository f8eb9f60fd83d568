package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** GLOBAL_POSITION_INT (33): fused position (degE7, mm), ground velocity (cm/s) and heading (cdeg). */
public record GlobalPositionInt(long timeBootMs, int lat, int lon, int alt, int relativeAlt, int vx, int vy,
                                int vz, int hdg)
        implements MavlinkMessage {
    public static final int ID = 33;
    public static final MessageDef DEF = MessageDef.builder(ID, "GLOBAL_POSITION_INT")
            .u32("time_boot_ms").i32("lat").i32("lon").i32("alt").i32("relative_alt").i16("vx").i16("vy")
            .i16("vz").u16("hdg")
            .build(GlobalPositionInt::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u32(timeBootMs).i32(lat).i32(lon).i32(alt).i32(relativeAlt).i16(vx).i16(vy).i16(vz).u16(hdg);
    }

    public static GlobalPositionInt decode(PayloadReader r) {
        return new GlobalPositionInt(r.u32(), r.i32(), r.i32(), r.i32(), r.i32(), r.i16(), r.i16(), r.i16(),
                r.u16());
    }
}
