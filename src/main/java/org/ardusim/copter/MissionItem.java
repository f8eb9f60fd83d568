package org.ardusim.copter;

import org.ardusim.mavlink.MavCmd;
import org.ardusim.mavlink.MavFrame;

/**
 * One mission item as the vehicle stores it (MAVLink MISSION_ITEM_INT without the transport fields): a
 * MAV_CMD, its frame, params 1–4, position and altitude. The item's seq is its index in the list sent.
 * Altitudes are relative to home in {@link MavFrame#GLOBAL_RELATIVE_ALT} (the usual frame).
 */
public record MissionItem(int command, int frame, float param1, float param2, float param3, float param4,
                          double latitudeDeg, double longitudeDeg, float altitudeM, boolean autocontinue) {

    /** NAV_WAYPOINT at a position, altitude relative to home, no hold. */
    public static MissionItem waypoint(double latDeg, double lonDeg, double altRelM) {
        return new MissionItem(MavCmd.NAV_WAYPOINT, MavFrame.GLOBAL_RELATIVE_ALT, 0, 0, 0, Float.NaN, latDeg, lonDeg,
                (float) altRelM, true);
    }

    /** NAV_TAKEOFF to an altitude relative to home (position ignored by ArduCopter). */
    public static MissionItem takeoff(double altRelM) {
        return new MissionItem(MavCmd.NAV_TAKEOFF, MavFrame.GLOBAL_RELATIVE_ALT, 0, 0, 0, Float.NaN, 0, 0,
                (float) altRelM, true);
    }

    /** NAV_LAND where the vehicle is (lat/lon 0). */
    public static MissionItem land() {
        return new MissionItem(MavCmd.NAV_LAND, MavFrame.GLOBAL_RELATIVE_ALT, 0, 0, 0, Float.NaN, 0, 0, 0, true);
    }

    /** NAV_RETURN_TO_LAUNCH. */
    public static MissionItem returnToLaunch() {
        return new MissionItem(MavCmd.NAV_RETURN_TO_LAUNCH, MavFrame.GLOBAL_RELATIVE_ALT, 0, 0, 0, 0, 0, 0, 0, true);
    }

    /** A home placeholder for item 0 (ArduPilot overwrites it with its own home). */
    public static MissionItem home(double latDeg, double lonDeg, double altAmslM) {
        return new MissionItem(MavCmd.NAV_WAYPOINT, MavFrame.GLOBAL, 0, 0, 0, 0, latDeg, lonDeg, (float) altAmslM, true);
    }

    /** True when the item has a position (a NAV command other than takeoff/land/RTL with lat/lon set). */
    public boolean hasPosition() {
        return command == MavCmd.NAV_WAYPOINT || command == MavCmd.NAV_SPLINE_WAYPOINT
                || command == MavCmd.NAV_LOITER_TIME || command == MavCmd.NAV_LOITER_UNLIM
                || command == MavCmd.NAV_LOITER_TURNS;
    }

    /** Same command, frame and autocontinue, params and position within float/1e-7 degree rounding. */
    public boolean sameAs(MissionItem o) {
        return command == o.command && frame == o.frame && autocontinue == o.autocontinue
                && close(param1, o.param1) && close(param2, o.param2) && close(param3, o.param3)
                && close(param4, o.param4) && Math.abs(latitudeDeg - o.latitudeDeg) < 2e-7
                && Math.abs(longitudeDeg - o.longitudeDeg) < 2e-7 && close(altitudeM, o.altitudeM);
    }

    private static boolean close(float a, float b) {
        if (Float.isNaN(a) || Float.isNaN(b)) {
            return Float.isNaN(a) == Float.isNaN(b) || a == 0 || b == 0;
        }
        return Math.abs(a - b) <= 1e-3f * Math.max(1f, Math.abs(a));
    }
}
