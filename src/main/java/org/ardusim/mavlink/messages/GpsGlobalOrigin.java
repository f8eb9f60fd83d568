package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** GPS_GLOBAL_ORIGIN (49): the origin of the vehicle's local frame (ArduPilot: the EKF origin, once it is set). */
public record GpsGlobalOrigin(int latitude, int longitude, int altitude, long timeUsec) implements MavlinkMessage {
    public static final int ID = 49;
    public static final MessageDef DEF = MessageDef.builder(ID, "GPS_GLOBAL_ORIGIN")
            .i32("latitude").i32("longitude").i32("altitude").extensions().u64("time_usec")
            .build(GpsGlobalOrigin::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.i32(latitude).i32(longitude).i32(altitude).u64(timeUsec);
    }

    public static GpsGlobalOrigin decode(PayloadReader r) {
        int latitude = r.i32();
        int longitude = r.i32();
        int altitude = r.i32();
        long timeUsec = r.u64();
        return new GpsGlobalOrigin(latitude, longitude, altitude, timeUsec);
    }
}
