package org.ardusim.mission;

/**
 * How the multicopter points its nose during AUTO missions: the values of ArduCopter's {@code WP_YAW_BEHAVIOR}
 * parameter, which is how the behaviour reaches the vehicle (see {@link MissionOptions#vehicleParameters()}).
 */
public enum YawBehavior {
    /** 0: keep the heading it had. */
    NEVER_CHANGE(0),
    /** 1: face the next waypoint. */
    FACE_NEXT_WAYPOINT(1),
    /** 2: face the next waypoint except during RTL (ArduCopter's default). */
    FACE_NEXT_WAYPOINT_EXCEPT_RTL(2),
    /** 3: face along the GPS course. */
    FACE_ALONG_GPS_COURSE(3);

    private final int paramValue;

    YawBehavior(int paramValue) {
        this.paramValue = paramValue;
    }

    /** The {@code WP_YAW_BEHAVIOR} value. */
    public int paramValue() {
        return paramValue;
    }

    /** The behaviour of a {@code WP_YAW_BEHAVIOR} value. */
    public static YawBehavior ofParamValue(int value) {
        for (YawBehavior b : values()) {
            if (b.paramValue == value) {
                return b;
            }
        }
        throw new IllegalArgumentException("WP_YAW_BEHAVIOR must be 0..3, got " + value);
    }
}
