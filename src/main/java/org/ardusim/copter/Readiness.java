package org.ardusim.copter;

/**
 * What a flight controller publishes about being ready to arm, as ArduPilot publishes it: the pre-arm bit of
 * SYS_STATUS (present, enabled and healthy once every pre-arm check passes, or while armed), the EKF's flags
 * (EKF_STATUS_REPORT: an absolute horizontal position, not in constant-position mode) and the GPS fix
 * (GPS_RAW_INT). A source the vehicle never sent is not required: a flight controller without EKF reports is
 * judged on the others. Immutable.
 *
 * @param preArmKnown   SYS_STATUS arrived with the pre-arm bit enabled
 * @param preArmHealthy that bit is healthy (checks pass, or armed)
 * @param ekfFlags      last EKF_STATUS_REPORT flags, -1 never received
 * @param gpsFixType    last GPS_RAW_INT fix type (0 none .. 3 3-D .. 6 RTK fixed), -1 never received
 * @param preArmText    the last "PreArm: ..." STATUSTEXT, null none
 */
public record Readiness(boolean preArmKnown, boolean preArmHealthy, int ekfFlags, int gpsFixType,
                        String preArmText) {
    /** MAV_SYS_STATUS_PREARM_CHECK. */
    public static final long PREARM_CHECK_BIT = 0x10000000L;
    /** EKF_STATUS_REPORT flag bits (ArduPilot's EKF_STATUS_FLAGS). */
    public static final int EKF_ATTITUDE = 1;
    public static final int EKF_VELOCITY_HORIZ = 2;
    public static final int EKF_POS_HORIZ_ABS = 16;
    public static final int EKF_CONST_POS_MODE = 128;
    /** GPS_FIX_TYPE_3D_FIX. */
    public static final int GPS_FIX_3D = 3;

    /** Nothing received yet. */
    public static final Readiness UNKNOWN = new Readiness(false, false, -1, -1, null);

    /** True when every source the vehicle sends says ready and at least one of them was received. */
    public boolean ready() {
        if (!preArmKnown && ekfFlags < 0 && gpsFixType < 0) {
            return false;
        }
        return (!preArmKnown || preArmHealthy) && (ekfFlags < 0 || ekfUsesPosition()) && (gpsFixType < 0
                || gpsFixType >= GPS_FIX_3D);
    }

    /** The EKF has attitude, horizontal velocity and an absolute horizontal position, not a constant one. */
    public boolean ekfUsesPosition() {
        int need = EKF_ATTITUDE | EKF_VELOCITY_HORIZ | EKF_POS_HORIZ_ABS;
        return ekfFlags >= 0 && (ekfFlags & need) == need && (ekfFlags & EKF_CONST_POS_MODE) == 0;
    }

    /** Why it is not ready, in a few words (for a progress line or a timeout error); "ready" when it is. */
    public String why() {
        if (ready()) {
            return "ready";
        }
        if (!preArmKnown && ekfFlags < 0 && gpsFixType < 0) {
            return "no SYS_STATUS, EKF or GPS report yet";
        }
        StringBuilder sb = new StringBuilder();
        if (gpsFixType >= 0 && gpsFixType < GPS_FIX_3D) {
            sb.append("GPS fix ").append(gpsFixType);
        }
        if (ekfFlags >= 0 && !ekfUsesPosition()) {
            sb.append(sb.length() > 0 ? ", " : "").append(String.format("EKF not using GPS (flags 0x%x)", ekfFlags));
        }
        if (preArmKnown && !preArmHealthy) {
            sb.append(sb.length() > 0 ? ", " : "").append("pre-arm checks failing");
        }
        if (preArmText != null) {
            sb.append(": ").append(preArmText);
        }
        return sb.toString();
    }

    public Readiness withPreArm(boolean known, boolean healthy) {
        return new Readiness(known, healthy, ekfFlags, gpsFixType, preArmText);
    }

    public Readiness withEkfFlags(int flags) {
        return new Readiness(preArmKnown, preArmHealthy, flags, gpsFixType, preArmText);
    }

    public Readiness withGpsFix(int fix) {
        return new Readiness(preArmKnown, preArmHealthy, ekfFlags, fix, preArmText);
    }

    public Readiness withPreArmText(String text) {
        return new Readiness(preArmKnown, preArmHealthy, ekfFlags, gpsFixType, text);
    }
}
