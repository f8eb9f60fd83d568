package org.ardusim.mavlink.messages;

import java.util.Arrays;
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

    /** Compares the arrays by content (a record's own equals compares array references). */
    @Override
    public boolean equals(Object other) {
        if (this == other) {
            return true;
        }
        if (!(other instanceof HomePosition o)) {
            return false;
        }
        return latitude == o.latitude && longitude == o.longitude && altitude == o.altitude
                && Float.compare(x, o.x) == 0 && Float.compare(y, o.y) == 0 && Float.compare(z, o.z) == 0
                && Arrays.equals(q, o.q) && Float.compare(approachX, o.approachX) == 0
                && Float.compare(approachY, o.approachY) == 0 && Float.compare(approachZ, o.approachZ) == 0
                && timeUsec == o.timeUsec;
    }

    @Override
    public int hashCode() {
        int h = 0;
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
        return "HomePosition[latitude=" + latitude + ", longitude=" + longitude + ", altitude=" + altitude + ", x="
                + x + ", y=" + y + ", z=" + z + ", q=" + Arrays.toString(q) + ", approachX=" + approachX
                + ", approachY=" + approachY + ", approachZ=" + approachZ + ", timeUsec=" + timeUsec + "]";
    }
}
