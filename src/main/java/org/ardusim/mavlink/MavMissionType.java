package org.ardusim.mavlink;

/** MAV_MISSION_TYPE: which list a mission transfer concerns. */
public final class MavMissionType {
    public static final int MISSION = 0;
    public static final int FENCE = 1;
    public static final int RALLY = 2;
    public static final int ALL = 255;

    private MavMissionType() {
    }
}
