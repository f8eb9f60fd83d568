package org.ardusim.mavlink;

/** MAV_SYS_STATUS_SENSOR bits of SYS_STATUS's present, enabled and health fields (the ones the project reads). */
public final class MavSysStatusSensor {
    /** Terrain: ArduCopter reports it present, enabled and healthy while TERRAIN_ENABLE is set. */
    public static final long TERRAIN = 0x400000L;
    /** Pre-arm checks: healthy once ArduPilot's pre-arm checks pass. */
    public static final long PREARM_CHECK = 0x10000000L;

    private MavSysStatusSensor() {
    }
}
