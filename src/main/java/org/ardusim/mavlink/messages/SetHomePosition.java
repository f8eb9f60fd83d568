package org.ardusim.mavlink.messages;

import java.util.Arrays;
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

    /** Compares the arrays by content (a record's own equals compares array references). */
    @Override
    public boolean equals(Object other) {
        if (this == other) {
            return true;
        }
        if (!(other instanceof SetHomePosition o)) {
            return false;
        }
        return targetSystem == o.targetSystem && latitude == o.latitude && longitude == o.longitude
                && altitude == o.altitude && Float.compare(x, o.x) == 0 && Float.compare(y, o.y) == 0
                && Float.compare(z, o.z) == 0 && Arrays.equals(q, o.q)
                && Float.compare(approachX, o.approachX) == 0 && Float.compare(approachY, o.approachY) == 0
                && Float.compare(approachZ, o.approachZ) == 0 && timeUsec == o.timeUsec;
    }

    @Override
    public int hashCode() {
        int h = 0;
        h = 31 * h + targetSystem;
        h = 31 * h + latitude;
        h = 31 * h + longitude;
        h = 31 * h + altitude;
        h = 31 * h + Float.hashCode(x);
        h = 31 * h + Float.hashCode(y);
        h = 31 * h + Float.hashCode(z);
        h = 31 * h + Arrays.hashCode(q);
        h = 31 * h + Float.hashCode(approachX);
        h = 31 * h + Float.hashCode(approachY);
        h = 31 * h + Float.hashCode(approachZ);
        h = 31 * h + Long.hashCode(timeUsec);
        return h;
    }

    @Override
    public String toString() {
        return "SetHomePosition[targetSystem=" + targetSystem + ", latitude=" + latitude + ", longitude="
                + longitude + ", altitude=" + altitude + ", x=" + x + ", y=" + y + ", z=" + z + ", q="
                + Arrays.toString(q) + ", approachX=" + approachX + ", approachY=" + approachY + ", approachZ="
                + approachZ + ", timeUsec=" + timeUsec + "]";
    }
}
