package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** ATTITUDE (30): roll, pitch, yaw (rad) and their rates (rad/s). */
public record Attitude(long timeBootMs, float roll, float pitch, float yaw, float rollspeed, float pitchspeed,
                       float yawspeed)
        implements MavlinkMessage {
    public static final int ID = 30;
    public static final MessageDef DEF = MessageDef.builder(ID, "ATTITUDE")
            .u32("time_boot_ms").f32("roll").f32("pitch").f32("yaw").f32("rollspeed").f32("pitchspeed")
            .f32("yawspeed")
            .build(Attitude::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u32(timeBootMs).f32(roll).f32(pitch).f32(yaw).f32(rollspeed).f32(pitchspeed).f32(yawspeed);
    }

    public static Attitude decode(PayloadReader r) {
        return new Attitude(r.u32(), r.f32(), r.f32(), r.f32(), r.f32(), r.f32(), r.f32());
    }
}
