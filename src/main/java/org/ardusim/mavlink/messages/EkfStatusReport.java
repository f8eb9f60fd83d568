package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** EKF_STATUS_REPORT (193): ArduPilot's EKF status flags and its variances. */
public record EkfStatusReport(int flags, float velocityVariance, float posHorizVariance, float posVertVariance,
                              float compassVariance, float terrainAltVariance, float airspeedVariance)
        implements MavlinkMessage {
    public static final int ID = 193;
    public static final MessageDef DEF = MessageDef.builder(ID, "EKF_STATUS_REPORT")
            .u16("flags").f32("velocity_variance").f32("pos_horiz_variance").f32("pos_vert_variance")
            .f32("compass_variance").f32("terrain_alt_variance").extensions().f32("airspeed_variance")
            .build(EkfStatusReport::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.f32(velocityVariance).f32(posHorizVariance).f32(posVertVariance).f32(compassVariance)
                .f32(terrainAltVariance).u16(flags).f32(airspeedVariance);
    }

    public static EkfStatusReport decode(PayloadReader r) {
        float velocityVariance = r.f32();
        float posHorizVariance = r.f32();
        float posVertVariance = r.f32();
        float compassVariance = r.f32();
        float terrainAltVariance = r.f32();
        int flags = r.u16();
        float airspeedVariance = r.f32();
        return new EkfStatusReport(flags, velocityVariance, posHorizVariance, posVertVariance, compassVariance,
                terrainAltVariance, airspeedVariance);
    }
}
