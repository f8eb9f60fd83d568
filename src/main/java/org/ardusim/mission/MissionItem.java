package org.ardusim.mission;

import java.util.Locale;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mavlink.MavFrame;
import org.ardusim.mission.geo.GeoPoint;

/**
 * One MAVLink mission item with the semantics of MISSION_ITEM_INT: a MAV_CMD number, a MAV_FRAME, params 1–4
 * (their meaning depends on the command, see common.xml), a position and the autocontinue flag. Latitude and
 * longitude are degrees, altitude metres in the item's frame (above home for
 * {@link MavFrame#GLOBAL_RELATIVE_ALT}, above mean sea level for {@link MavFrame#GLOBAL}). The sequence number
 * is the item's index in its list, so it is not stored here.
 */
public record MissionItem(int command, int frame, double param1, double param2, double param3, double param4,
        double latDeg, double lonDeg, double altM, boolean autoContinue) {

    public MissionItem {
        if (!Double.isFinite(latDeg) || !Double.isFinite(lonDeg) || !Double.isFinite(altM)) {
            throw new IllegalArgumentException("mission item position must be finite, got " + latDeg + ", "
                    + lonDeg + ", " + altM);
        }
    }

    /** The home item (index 0 of a vehicle's list): absolute altitude, frame GLOBAL. */
    public static MissionItem home(double latDeg, double lonDeg, double altM) {
        return new MissionItem(MavCmd.NAV_WAYPOINT, MavFrame.GLOBAL, 0, 0, 0, 0, latDeg, lonDeg, altM, true);
    }

    /** NAV_TAKEOFF to an altitude above home, at the vehicle's current position. */
    public static MissionItem takeoff(double altM) {
        return new MissionItem(MavCmd.NAV_TAKEOFF, MavFrame.GLOBAL_RELATIVE_ALT, 0, 0, 0, 0, 0, 0, altM, true);
    }

    /** NAV_WAYPOINT at an altitude above home, no hold, default acceptance radius. */
    public static MissionItem waypoint(double latDeg, double lonDeg, double altM) {
        return new MissionItem(MavCmd.NAV_WAYPOINT, MavFrame.GLOBAL_RELATIVE_ALT, 0, 0, 0, 0, latDeg, lonDeg, altM,
                true);
    }

    /** NAV_SPLINE_WAYPOINT at an altitude above home. */
    public static MissionItem splineWaypoint(double latDeg, double lonDeg, double altM) {
        return new MissionItem(MavCmd.NAV_SPLINE_WAYPOINT, MavFrame.GLOBAL_RELATIVE_ALT, 0, 0, 0, 0, latDeg, lonDeg,
                altM, true);
    }

    /** NAV_LAND at a position (0, 0 means where the vehicle is). */
    public static MissionItem land(double latDeg, double lonDeg) {
        return new MissionItem(MavCmd.NAV_LAND, MavFrame.GLOBAL_RELATIVE_ALT, 0, 0, 0, 0, latDeg, lonDeg, 0, true);
    }

    /** NAV_RETURN_TO_LAUNCH (the vehicle's RTL_ALT parameter decides the return altitude). */
    public static MissionItem returnToLaunch() {
        return new MissionItem(MavCmd.NAV_RETURN_TO_LAUNCH, MavFrame.GLOBAL_RELATIVE_ALT, 0, 0, 0, 0, 0, 0, 0, true);
    }

    /** DO_CHANGE_SPEED: ground speed (param1 = 1) in m/s (param2), throttle unchanged (param3 = -1). */
    public static MissionItem changeSpeed(double speedMps) {
        return new MissionItem(MavCmd.DO_CHANGE_SPEED, MavFrame.MISSION, 1, speedMps, -1, 0, 0, 0, 0, true);
    }

    /** True for NAV_WAYPOINT and NAV_SPLINE_WAYPOINT. */
    public boolean isWaypoint() {
        return command == MavCmd.NAV_WAYPOINT || command == MavCmd.NAV_SPLINE_WAYPOINT;
    }

    /** True for NAV_LAND and NAV_RETURN_TO_LAUNCH, the commands that end a flight. */
    public boolean isMissionEnd() {
        return command == MavCmd.NAV_LAND || command == MavCmd.NAV_RETURN_TO_LAUNCH;
    }

    /** True when the position fields mean a place to fly to (waypoints, loiter, and LAND with a position). */
    public boolean hasPosition() {
        return switch (command) {
            case MavCmd.NAV_WAYPOINT, MavCmd.NAV_SPLINE_WAYPOINT, MavCmd.NAV_LOITER_TIME,
                    MavCmd.NAV_LOITER_UNLIM, MavCmd.NAV_LOITER_TURNS -> true;
            case MavCmd.NAV_LAND -> latDeg != 0 || lonDeg != 0;
            default -> false;
        };
    }

    /** Latitude as MISSION_ITEM_INT's {@code x}: degrees × 10⁷, rounded. */
    public int latE7() {
        return (int) Math.round(latDeg * 1e7);
    }

    /** Longitude as MISSION_ITEM_INT's {@code y}: degrees × 10⁷, rounded. */
    public int lonE7() {
        return (int) Math.round(lonDeg * 1e7);
    }

    /** The item's position (meaningful when {@link #hasPosition()}). */
    public GeoPoint position() {
        return new GeoPoint(latDeg, lonDeg, altM);
    }

    public MissionItem withParams(double p1, double p2, double p3, double p4) {
        return new MissionItem(command, frame, p1, p2, p3, p4, latDeg, lonDeg, altM, autoContinue);
    }

    public MissionItem withAltM(double newAltM) {
        return new MissionItem(command, frame, param1, param2, param3, param4, latDeg, lonDeg, newAltM, autoContinue);
    }

    public MissionItem withFrame(int newFrame) {
        return new MissionItem(command, newFrame, param1, param2, param3, param4, latDeg, lonDeg, altM, autoContinue);
    }

    /** Name of the command without the {@code MAV_CMD_NAV_}/{@code MAV_CMD_} prefix, or its number. */
    public String commandName() {
        return commandName(command);
    }

    /** Name of a MAV_CMD number as used in logs and error messages, e.g. {@code WAYPOINT}, {@code TAKEOFF}. */
    public static String commandName(int command) {
        return switch (command) {
            case MavCmd.NAV_WAYPOINT -> "WAYPOINT";
            case MavCmd.NAV_SPLINE_WAYPOINT -> "SPLINE_WAYPOINT";
            case MavCmd.NAV_TAKEOFF -> "TAKEOFF";
            case MavCmd.NAV_LAND -> "LAND";
            case MavCmd.NAV_RETURN_TO_LAUNCH -> "RETURN_TO_LAUNCH";
            case MavCmd.NAV_LOITER_TIME -> "LOITER_TIME";
            case MavCmd.NAV_LOITER_UNLIM -> "LOITER_UNLIM";
            case MavCmd.NAV_LOITER_TURNS -> "LOITER_TURNS";
            case MavCmd.DO_CHANGE_SPEED -> "DO_CHANGE_SPEED";
            case MavCmd.NAV_DELAY -> "DELAY";
            case MavCmd.CONDITION_YAW -> "CONDITION_YAW";
            default -> "MAV_CMD " + command;
        };
    }

    @Override
    public String toString() {
        StringBuilder s = new StringBuilder(commandName()).append('(').append(command).append(')');
        s.append(String.format(Locale.ROOT, " frame=%d p=[%s, %s, %s, %s]", frame, num(param1), num(param2),
                num(param3), num(param4)));
        s.append(String.format(Locale.ROOT, " %.7f,%.7f %s m", latDeg, lonDeg, num(altM)));
        if (!autoContinue) {
            s.append(" no-autocontinue");
        }
        return s.toString();
    }

    private static String num(double v) {
        return v == Math.rint(v) && Math.abs(v) < 1e15 ? Long.toString((long) v) : Double.toString(v);
    }
}
