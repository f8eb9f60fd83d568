package org.ardusim.mavlink;

/** MAV_LANDED_STATE values of EXTENDED_SYS_STATE.landed_state. */
public final class MavLandedState {
    public static final int UNDEFINED = 0;
    public static final int ON_GROUND = 1;
    public static final int IN_AIR = 2;
    public static final int TAKEOFF = 3;
    public static final int LANDING = 4;

    private MavLandedState() {
    }
}
