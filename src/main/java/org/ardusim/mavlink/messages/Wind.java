package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** WIND (168): ArduPilot's wind estimate: direction the wind comes from (deg), speed and vertical speed (m/s). */
public record Wind(float direction, float speed, float speedZ)
        implements MavlinkMessage {
    public static final int ID = 168;
    public static final MessageDef DEF = MessageDef.builder(ID, "WIND")
            .f32("direction").f32("speed").f32("speed_z")
            .build(Wind::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.f32(direction).f32(speed).f32(speedZ);
    }

    public static Wind decode(PayloadReader r) {
        return new Wind(r.f32(), r.f32(), r.f32());
    }
}
