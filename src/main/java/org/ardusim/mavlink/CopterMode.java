package org.ardusim.mavlink;

import java.util.Locale;

/** ArduCopter flight mode numbers (HEARTBEAT.custom_mode), with the names ArduPilot and its GCSs use. */
public enum CopterMode {
    STABILIZE(0), ACRO(1), ALT_HOLD(2), AUTO(3), GUIDED(4), LOITER(5), RTL(6), CIRCLE(7), LAND(9), DRIFT(11),
    SPORT(13), FLIP(14), AUTOTUNE(15), POSHOLD(16), BRAKE(17), THROW(18), AVOID_ADSB(19), GUIDED_NOGPS(20),
    SMART_RTL(21), FLOWHOLD(22), FOLLOW(23), ZIGZAG(24), SYSTEMID(25), AUTOROTATE(26), AUTO_RTL(27), TURTLE(28);

    private static final CopterMode[] BY_NUMBER = new CopterMode[32];

    static {
        for (CopterMode m : values()) {
            BY_NUMBER[m.number] = m;
        }
    }

    private final int number;

    CopterMode(int number) {
        this.number = number;
    }

    /** The custom_mode number. */
    public int number() {
        return number;
    }

    /** The mode with this number, or null when ArduCopter has none. */
    public static CopterMode of(long number) {
        return number >= 0 && number < BY_NUMBER.length ? BY_NUMBER[(int) number] : null;
    }

    /** Parses a mode name, case-insensitively ("guided", "ALT_HOLD"); null when unknown. */
    public static CopterMode parse(String name) {
        try {
            return valueOf(name.trim().toUpperCase(Locale.ROOT));
        } catch (IllegalArgumentException e) {
            return null;
        }
    }
}
