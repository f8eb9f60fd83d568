package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** VFR_HUD (74): HUD metrics: air and ground speed (m/s), heading (deg), throttle (%), altitude, climb. */
public record VfrHud(float airspeed, float groundspeed, int heading, int throttle, float alt, float climb)
        implements MavlinkMessage {
    public static final int ID = 74;
    public static final MessageDef DEF = MessageDef.builder(ID, "VFR_HUD")
            .f32("airspeed").f32("groundspeed").i16("heading").u16("throttle").f32("alt").f32("climb")
            .build(VfrHud::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.f32(airspeed).f32(groundspeed).f32(alt).f32(climb).i16(heading).u16(throttle);
    }

    public static VfrHud decode(PayloadReader r) {
        float airspeed = r.f32();
        float groundspeed = r.f32();
        float alt = r.f32();
        float climb = r.f32();
        int heading = r.i16();
        int throttle = r.u16();
        return new VfrHud(airspeed, groundspeed, heading, throttle, alt, climb);
    }
}
