package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** SET_POSITION_TARGET_GLOBAL_INT (86): a position (degE7), velocity or acceleration target in a global frame. */
public record SetPositionTargetGlobalInt(long timeBootMs, int targetSystem, int targetComponent,
                                         int coordinateFrame, int typeMask, int latInt, int lonInt, float alt,
                                         float vx, float vy, float vz, float afx, float afy, float afz,
                                         float yaw, float yawRate)
        implements MavlinkMessage {
    public static final int ID = 86;
    public static final MessageDef DEF = MessageDef.builder(ID, "SET_POSITION_TARGET_GLOBAL_INT")
            .u32("time_boot_ms").u8("target_system").u8("target_component").u8("coordinate_frame")
            .u16("type_mask").i32("lat_int").i32("lon_int").f32("alt").f32("vx").f32("vy").f32("vz").f32("afx")
            .f32("afy").f32("afz").f32("yaw").f32("yaw_rate")
            .build(SetPositionTargetGlobalInt::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u32(timeBootMs).i32(latInt).i32(lonInt).f32(alt).f32(vx).f32(vy).f32(vz).f32(afx).f32(afy)
                .f32(afz).f32(yaw).f32(yawRate).u16(typeMask).u8(targetSystem).u8(targetComponent)
                .u8(coordinateFrame);
    }

    public static SetPositionTargetGlobalInt decode(PayloadReader r) {
        long timeBootMs = r.u32();
        int latInt = r.i32();
        int lonInt = r.i32();
        float alt = r.f32();
        float vx = r.f32();
        float vy = r.f32();
        float vz = r.f32();
        float afx = r.f32();
        float afy = r.f32();
        float afz = r.f32();
        float yaw = r.f32();
        float yawRate = r.f32();
        int typeMask = r.u16();
        int targetSystem = r.u8();
        int targetComponent = r.u8();
        int coordinateFrame = r.u8();
        return new SetPositionTargetGlobalInt(timeBootMs, targetSystem, targetComponent, coordinateFrame,
                typeMask, latInt, lonInt, alt, vx, vy, vz, afx, afy, afz, yaw, yawRate);
    }
}
