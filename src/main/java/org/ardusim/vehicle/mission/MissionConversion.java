package org.ardusim.vehicle.mission;

import org.ardusim.mavlink.MavCmd;
import org.ardusim.mavlink.MavFrame;
import org.ardusim.mavlink.MavMissionResult;

/**
 * What ArduCopter 4.7 keeps of an uploaded mission item (AP_Mission's storage rules), so that a read-back answers
 * what a real ArduCopter answers: each command keeps only the parameters it stores (as the integer or float type it
 * stores them in), locations keep latitude and longitude and the altitude in whole centimetres, the frame becomes
 * GLOBAL or GLOBAL_RELATIVE_ALT (the non-INT numbers), commands without a location come back in frame 0 at
 * 0, 0, 0, and autocontinue is always 1. For example a NAV_WAYPOINT keeps its hold time (param1, whole seconds)
 * and loses its acceptance radius (param2): ArduCopter flies every waypoint with WPNAV_RADIUS.
 */
public final class MissionConversion {
    /** AP_Common's LOCATION_ALT_MAX_M: the largest altitude a stored location holds. */
    private static final float ALT_MAX_M = 83000;

    private MissionConversion() {
    }

    /** Commands whose x, y, z are a location (AP_Mission's {@code stored_in_location}), of those we accept. */
    public static boolean hasLocation(int command) {
        return MissionItem.isNavCommand(command) && command != MavCmd.NAV_DELAY
                && command != MavCmd.NAV_RETURN_TO_LAUNCH || command == MavCmd.DO_SET_HOME;
    }

    /** MAV_MISSION_ACCEPTED, or the result ArduPilot refuses the item with. */
    public static int validate(MissionItem it) {
        if (!MissionItem.isSupported(it.command())) {
            return MavMissionResult.UNSUPPORTED;
        }
        // AP_Mission's sanity check: no infinity, NaN only in param4 of the commands that allow it
        boolean nanP4 = it.command() == MavCmd.NAV_WAYPOINT || it.command() == MavCmd.NAV_LOITER_UNLIM
                || it.command() == MavCmd.NAV_LAND || it.command() == MavCmd.NAV_TAKEOFF;
        if (Float.isNaN(it.param1()) || Float.isInfinite(it.param1())) {
            return MavMissionResult.INVALID_PARAM1;
        }
        if (Float.isNaN(it.param2()) || Float.isInfinite(it.param2())) {
            return MavMissionResult.INVALID_PARAM2;
        }
        if (Float.isNaN(it.param3()) || Float.isInfinite(it.param3())) {
            return MavMissionResult.INVALID_PARAM3;
        }
        if ((!nanP4 && Float.isNaN(it.param4())) || Float.isInfinite(it.param4())) {
            return MavMissionResult.INVALID_PARAM4;
        }
        if (!hasLocation(it.command())) {
            return MavMissionResult.ACCEPTED;
        }
        if (Math.abs(it.latE7()) > 900_000_000) {
            return MavMissionResult.INVALID_PARAM5_X;
        }
        if (Math.abs((long) it.lonE7()) > 1_800_000_000L) {
            return MavMissionResult.INVALID_PARAM6_Y;
        }
        if (Float.isNaN(it.altM()) || Math.abs(it.altM()) >= ALT_MAX_M) {
            return MavMissionResult.INVALID_PARAM7;
        }
        int f = it.frame();
        if (f != MavFrame.MISSION && f != MavFrame.GLOBAL && f != MavFrame.GLOBAL_INT
                && f != MavFrame.GLOBAL_RELATIVE_ALT && f != MavFrame.GLOBAL_RELATIVE_ALT_INT
                && f != MavFrame.GLOBAL_TERRAIN_ALT && f != MavFrame.GLOBAL_TERRAIN_ALT_INT) {
            return MavMissionResult.UNSUPPORTED_FRAME;
        }
        return MavMissionResult.ACCEPTED;
    }

    /** The item as ArduCopter stores it and sends it back (call after {@link #validate} accepted it). */
    public static MissionItem stored(MissionItem it) {
        int c = it.command();
        float p1 = 0, p2 = 0, p3 = 0, p4 = 0;
        switch (c) {
            case MavCmd.NAV_WAYPOINT, MavCmd.NAV_SPLINE_WAYPOINT, MavCmd.NAV_TAKEOFF, MavCmd.DO_SET_HOME ->
                    p1 = u16(it.param1());
            case MavCmd.NAV_LOITER_UNLIM -> p3 = u16(Math.abs(it.param3())) * (it.param3() < 0 ? -1 : 1);
            case MavCmd.NAV_LOITER_TURNS -> {
                float turns = it.param1();
                boolean fraction = turns > 0 && turns < 1;
                p1 = Math.min(255, (int) (fraction ? turns * 256 : turns)) / (fraction ? 256f : 1f);
                float r = Math.abs(it.param3());
                p3 = (r <= 255 ? (int) r : Math.min(255, (int) (r * 0.1f)) * 10) * (it.param3() < 0 ? -1 : 1);
                p4 = it.param4() > 0 ? 1 : 0;
            }
            case MavCmd.NAV_LOITER_TIME -> {
                p1 = u16(it.param1());
                p3 = it.param3() < 0 ? -1 : 1;
                p4 = it.param4() > 0 ? 1 : 0;
            }
            case MavCmd.NAV_LAND -> {
                p1 = u16(it.param1());
                p4 = !Float.isNaN(it.param4()) && it.param4() < 0 ? -1 : 1;
            }
            case MavCmd.NAV_DELAY -> {
                p1 = it.param1();
                p2 = (byte) (int) it.param2();
                p3 = (byte) (int) it.param3();
                p4 = (byte) (int) it.param4();
            }
            case MavCmd.CONDITION_DELAY -> p1 = it.param1();
            case MavCmd.CONDITION_YAW -> {
                p1 = it.param1();
                p2 = it.param2();
                p3 = (byte) (int) it.param3();
                p4 = ((int) it.param4()) & 0xFF;
            }
            case MavCmd.DO_JUMP -> {
                p1 = u16(it.param1());
                p2 = (short) (int) it.param2();
            }
            case MavCmd.DO_CHANGE_SPEED -> {
                p1 = ((int) it.param1()) & 0xFF;
                p2 = it.param2();
                p3 = it.param3();
            }
            default -> {
                // NAV_RETURN_TO_LAUNCH keeps nothing
            }
        }
        if (!hasLocation(c)) {
            return new MissionItem(it.seq(), MavFrame.GLOBAL, c, 1, p1, p2, p3, p4, 0, 0, 0);
        }
        int f = it.frame();
        boolean terrain = f == MavFrame.GLOBAL_TERRAIN_ALT || f == MavFrame.GLOBAL_TERRAIN_ALT_INT;
        boolean relative = terrain || f == MavFrame.GLOBAL_RELATIVE_ALT || f == MavFrame.GLOBAL_RELATIVE_ALT_INT;
        int frame = terrain ? MavFrame.GLOBAL_TERRAIN_ALT : relative ? MavFrame.GLOBAL_RELATIVE_ALT : MavFrame.GLOBAL;
        float altM = (int) (it.altM() * 100.0f) * 0.01f;
        return new MissionItem(it.seq(), frame, c, 1, p1, p2, p3, p4, it.latE7(), it.lonE7(), altM);
    }

    /** A float stored in a uint16_t (C's conversion through int: truncated, wrapped). */
    private static float u16(float f) {
        return ((int) f) & 0xFFFF;
    }
}
