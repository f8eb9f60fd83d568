package org.ardusim.copter;

/**
 * What a flight controller publishes about being ready to arm, as ArduPilot publishes it: the pre-arm bit of
 * SYS_STATUS (present, enabled and healthy once every pre-arm check passes, or while armed), the EKF's flags
 * (EKF_STATUS_REPORT: an absolute horizontal position, not in constant-position mode) and the GPS fix
 * (GPS_RAW_INT). Each of the three is required until it arrives, unless the vehicle refused to stream it (a
 * flight controller without EKF reports is judged on the others): readiness is never decided on the first
 * message alone while the others are still on their way. Immutable.
 *
 * @param sysStatusSeen a SYS_STATUS arrived
 * @param preArmKnown   SYS_STATUS arrived with the pre-arm bit enabled (ArduPilot: ARMING_CHECK not 0)
 * @param preArmHealthy that bit is healthy (checks pass, or armed)
 * @param ekfFlags      last EKF_STATUS_REPORT flags, -1 never received
 * @param gpsFixType    last GPS_RAW_INT fix type (0 none .. 3 3-D .. 6 RTK fixed), -1 never received
 * @param preArmText    the last "PreArm: ..." STATUSTEXT, null none
 * @param refused       the sources whose stream the vehicle refused ({@link #SYS_STATUS}, {@link #EKF}, {@link #GPS})
 */
public record Readiness(boolean sysStatusSeen, boolean preArmKnown, boolean preArmHealthy, int ekfFlags,
                        int gpsFixType, String preArmText, int refused) {
    /** EKF_STATUS_REPORT flag bits (ArduPilot's EKF_STATUS_FLAGS). */
    public static final int EKF_ATTITUDE = 1;
    public static final int EKF_VELOCITY_HORIZ = 2;
    public static final int EKF_POS_HORIZ_ABS = 16;
    public static final int EKF_CONST_POS_MODE = 128;
    /** GPS_FIX_TYPE_3D_FIX. */
    public static final int GPS_FIX_3D = 3;
    /** Sources, for {@link #refused}. */
    public static final int SYS_STATUS = 1;
    public static final int EKF = 2;
    public static final int GPS = 4;

    /** Nothing received yet. */
    public static final Readiness UNKNOWN = new Readiness(false, false, false, -1, -1, null, 0);

    /**
     * True when every source says ready: each one received (or refused by the vehicle) and at least one received.
     */
    public boolean ready() {
        if (!sysStatusSeen && ekfFlags < 0 && gpsFixType < 0) {
            return false;
        }
        boolean preArm = sysStatusSeen ? !preArmKnown || preArmHealthy : refusedSource(SYS_STATUS);
        boolean ekf = ekfFlags >= 0 ? ekfUsesPosition() : refusedSource(EKF);
        boolean gps = gpsFixType >= 0 ? gpsFixType >= GPS_FIX_3D : refusedSource(GPS);
        return preArm && ekf && gps;
    }

    private boolean refusedSource(int source) {
        return (refused & source) != 0;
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
        if (!sysStatusSeen && ekfFlags < 0 && gpsFixType < 0) {
            return "no SYS_STATUS, EKF or GPS report yet" + (preArmText == null ? "" : ": " + preArmText);
        }
        StringBuilder sb = new StringBuilder();
        if (gpsFixType >= 0 && gpsFixType < GPS_FIX_3D) {
            sb.append("GPS fix ").append(gpsFixType);
        } else if (gpsFixType < 0 && !refusedSource(GPS)) {
            sb.append("no GPS_RAW_INT yet");
        }
        if (ekfFlags >= 0 && !ekfUsesPosition()) {
            sb.append(sb.length() > 0 ? ", " : "").append(String.format("EKF not using GPS (flags 0x%x)", ekfFlags));
        } else if (ekfFlags < 0 && !refusedSource(EKF)) {
            sb.append(sb.length() > 0 ? ", " : "").append("no EKF_STATUS_REPORT yet");
        }
        if (preArmKnown && !preArmHealthy) {
            sb.append(sb.length() > 0 ? ", " : "").append("pre-arm checks failing");
        } else if (!sysStatusSeen && !refusedSource(SYS_STATUS)) {
            sb.append(sb.length() > 0 ? ", " : "").append("no SYS_STATUS yet");
        }
        if (preArmText != null) {
            sb.append(": ").append(preArmText);
        }
        return sb.toString();
    }

    public Readiness withPreArm(boolean known, boolean healthy) {
        return new Readiness(true, known, healthy, ekfFlags, gpsFixType, preArmText, refused);
    }

    public Readiness withEkfFlags(int flags) {
        return new Readiness(sysStatusSeen, preArmKnown, preArmHealthy, flags, gpsFixType, preArmText, refused);
    }

    public Readiness withGpsFix(int fix) {
        return new Readiness(sysStatusSeen, preArmKnown, preArmHealthy, ekfFlags, fix, preArmText, refused);
    }

    public Readiness withPreArmText(String text) {
        return new Readiness(sysStatusSeen, preArmKnown, preArmHealthy, ekfFlags, gpsFixType, text, refused);
    }

    /** The vehicle refused to stream {@code source} ({@link #SYS_STATUS}, {@link #EKF}, {@link #GPS}). */
    public Readiness withRefused(int source) {
        return new Readiness(sysStatusSeen, preArmKnown, preArmHealthy, ekfFlags, gpsFixType, preArmText,
                refused | source);
    }
}
