package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** SET_POSITION_TARGET_LOCAL_NED (84): a position, velocity or acceleration target in a local frame. */
public record SetPositionTargetLocalNed(long timeBootMs, int targetSystem, int targetComponent,
                                        int coordinateFrame, int typeMask, float x, float y, float z, float vx,
                                        float vy, float vz, float afx, float afy, float afz, float yaw,
                                        float yawRate)
        implements MavlinkMessage {
    public static final int ID = 84;
    public static final MessageDef DEF = MessageDef.builder(ID, "SET_POSITION_TARGET_LOCAL_NED")
            .u32("time_boot_ms").u8("target_system").u8("target_component").u8("coordinate_frame")
            .u16("type_mask").f32("x").f32("y").f32("z").f32("vx").f32("vy").f32("vz").f32("afx").f32("afy")
            .f32("afz").f32("yaw").f32("yaw_rate")
            .build(SetPositionTargetLocalNed::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u32(timeBootMs).f32(x).f32(y).f32(z).f32(vx).f32(vy).f32(vz).f32(afx).f32(afy).f32(afz)
                .f32(yaw).f32(yawRate).u16(typeMask).u8(targetSystem).u8(targetComponent).u8(coordinateFrame);
    }

    public static SetPositionTargetLocalNed decode(PayloadReader r) {
        long timeBootMs = r.u32();
        float x = r.f32();
        float y = r.f32();
        float z = r.f32();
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
        return new SetPositionTargetLocalNed(timeBootMs, targetSystem, targetComponent, coordinateFrame,
                typeMask, x, y, z, vx, vy, vz, afx, afy, afz, yaw, yawRate);
    }
}
