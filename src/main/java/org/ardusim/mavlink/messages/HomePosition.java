package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.FieldType;
import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** HOME_POSITION (242): the home position (degE7, mm), its local coordinates and the approach vector. */
public record HomePosition(int latitude, int longitude, int altitude, float x, float y, float z, float[] q,
                           float approachX, float approachY, float approachZ, long timeUsec)
        implements MavlinkMessage {
    public static final int ID = 242;
    public static final MessageDef DEF = MessageDef.builder(ID, "HOME_POSITION")
            .i32("latitude").i32("longitude").i32("altitude").f32("x").f32("y").f32("z")
            .array("q", FieldType.FLOAT, 4).f32("approach_x").f32("approach_y").f32("approach_z").extensions()
            .u64("time_usec")
            .build(HomePosition::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.i32(latitude).i32(longitude).i32(altitude).f32(x).f32(y).f32(z).f32s(q, 4).f32(approachX)
                .f32(approachY).f32(approachZ).u64(timeUsec);
    }

    public static HomePosition decode(PayloadReader r) {
        return new HomePosition(r.i32(), r.i32(), r.i32(), r.f32(), r.f32(), r.f32(), r.f32s(4), r.f32(),
                r.f32(), r.f32(), r.u64());
    }
}
