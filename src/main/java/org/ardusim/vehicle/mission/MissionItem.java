package org.ardusim.vehicle.mission;

import org.ardusim.mavlink.MavCmd;

/**
 * One stored mission item, whichever message carried it: latitude and longitude in degE7 (MISSION_ITEM's float
 * degrees are converted), altitude in metres in the item's frame.
 */
public record MissionItem(int seq, int frame, int command, int autocontinue, float param1, float param2, float param3,
                          float param4, int latE7, int lonE7, float altM) {

    /** True for navigation commands (the ones that move the vehicle and are sequenced as "current"). */
    public boolean isNav() {
        return isNavCommand(command);
    }

    public static boolean isNavCommand(int c) {
        return c == MavCmd.NAV_WAYPOINT || c == MavCmd.NAV_SPLINE_WAYPOINT || c == MavCmd.NAV_TAKEOFF
                || c == MavCmd.NAV_LAND || c == MavCmd.NAV_RETURN_TO_LAUNCH || c == MavCmd.NAV_LOITER_UNLIM
                || c == MavCmd.NAV_LOITER_TIME || c == MavCmd.NAV_LOITER_TURNS || c == MavCmd.NAV_DELAY;
    }

    /** Commands the vehicle accepts in a mission upload. */
    public static boolean isSupported(int c) {
        return isNavCommand(c) || c == MavCmd.DO_CHANGE_SPEED || c == MavCmd.DO_JUMP || c == MavCmd.DO_SET_HOME
                || c == MavCmd.CONDITION_YAW || c == MavCmd.CONDITION_DELAY;
    }

    public MissionItem withSeq(int s) {
        return new MissionItem(s, frame, command, autocontinue, param1, param2, param3, param4, latE7, lonE7, altM);
    }
}
