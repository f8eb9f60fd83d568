package org.ardusim.mavlink;

/** MAV_FRAME: coordinate frames of mission items and position targets. */
public final class MavFrame {
    public static final int GLOBAL = 0;
    public static final int LOCAL_NED = 1;
    public static final int MISSION = 2;
    public static final int GLOBAL_RELATIVE_ALT = 3;
    public static final int LOCAL_ENU = 4;
    public static final int GLOBAL_INT = 5;
    public static final int GLOBAL_RELATIVE_ALT_INT = 6;
    public static final int LOCAL_OFFSET_NED = 7;
    public static final int BODY_NED = 8;
    public static final int BODY_OFFSET_NED = 9;
    public static final int GLOBAL_TERRAIN_ALT = 10;
    public static final int GLOBAL_TERRAIN_ALT_INT = 11;
    public static final int BODY_FRD = 12;

    private MavFrame() {
    }
}
