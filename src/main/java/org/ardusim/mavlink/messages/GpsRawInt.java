package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** GPS_RAW_INT (24): raw GPS fix: position (degE7, mm), accuracy, ground speed (cm/s), course (cdeg), satellites. */
public record GpsRawInt(long timeUsec, int fixType, int lat, int lon, int alt, int eph, int epv, int vel,
                        int cog, int satellitesVisible, int altEllipsoid, long hAcc, long vAcc, long velAcc,
                        long hdgAcc, int yaw)
        implements MavlinkMessage {
    public static final int ID = 24;
    public static final MessageDef DEF = MessageDef.builder(ID, "GPS_RAW_INT")
            .u64("time_usec").u8("fix_type").i32("lat").i32("lon").i32("alt").u16("eph").u16("epv").u16("vel")
            .u16("cog").u8("satellites_visible").extensions().i32("alt_ellipsoid").u32("h_acc").u32("v_acc")
            .u32("vel_acc").u32("hdg_acc").u16("yaw")
            .build(GpsRawInt::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u64(timeUsec).i32(lat).i32(lon).i32(alt).u16(eph).u16(epv).u16(vel).u16(cog).u8(fixType)
                .u8(satellitesVisible).i32(altEllipsoid).u32(hAcc).u32(vAcc).u32(velAcc).u32(hdgAcc).u16(yaw);
    }

    public static GpsRawInt decode(PayloadReader r) {
        long timeUsec = r.u64();
        int lat = r.i32();
        int lon = r.i32();
        int alt = r.i32();
        int eph = r.u16();
        int epv = r.u16();
        int vel = r.u16();
        int cog = r.u16();
        int fixType = r.u8();
        int satellitesVisible = r.u8();
        int altEllipsoid = r.i32();
        long hAcc = r.u32();
        long vAcc = r.u32();
        long velAcc = r.u32();
        long hdgAcc = r.u32();
        int yaw = r.u16();
        return new GpsRawInt(timeUsec, fixType, lat, lon, alt, eph, epv, vel, cog, satellitesVisible,
                altEllipsoid, hAcc, vAcc, velAcc, hdgAcc, yaw);
    }
}
