package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.FieldType;
import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** SET_HOME_POSITION (243): sets the home position; answered by HOME_POSITION. */
public record SetHomePosition(int targetSystem, int latitude, int longitude, int altitude, float x, float y,
                              float z, float[] q, float approachX, float approachY, float approachZ,
                              long timeUsec)
        implements MavlinkMessage {
    public static final int ID = 243;
    public static final MessageDef DEF = MessageDef.builder(ID, "SET_HOME_POSITION")
            .u8("target_system").i32("latitude").i32("longitude").i32("altitude").f32("x").f32("y").f32("z")
            .array("q", FieldType.FLOAT, 4).f32("approach_x").f32("approach_y").f32("approach_z").extensions()
            .u64("time_usec")
            .build(SetHomePosition::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.i32(latitude).i32(longitude).i32(altitude).f32(x).f32(y).f32(z).f32s(q, 4).f32(approachX)
                .f32(approachY).f32(approachZ).u8(targetSystem).u64(timeUsec);
    }

    public static SetHomePosition decode(PayloadReader r) {
        int latitude = r.i32();
        int longitude = r.i32();
        int altitude = r.i32();
        float x = r.f32();
        float y = r.f32();
        float z = r.f32();
        float[] q = r.f32s(4);
        float approachX = r.f32();
        float approachY = r.f32();
        float approachZ = r.f32();
        int targetSystem = r.u8();
        long timeUsec = r.u64();
        return new SetHomePosition(targetSystem, latitude, longitude, altitude, x, y, z, q, approachX,
                approachY, approachZ, timeUsec);
    }
}
