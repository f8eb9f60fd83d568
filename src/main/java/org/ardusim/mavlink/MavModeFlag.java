package org.ardusim.mavlink;

/** MAV_MODE_FLAG bits of HEARTBEAT.base_mode. */
public final class MavModeFlag {
    public static final int CUSTOM_MODE_ENABLED = 1;
    public static final int TEST_ENABLED = 2;
    public static final int AUTO_ENABLED = 4;
    public static final int GUIDED_ENABLED = 8;
    public static final int STABILIZE_ENABLED = 16;
    public static final int HIL_ENABLED = 32;
    public static final int MANUAL_INPUT_ENABLED = 64;
    public static final int SAFETY_ARMED = 128;

    private MavModeFlag() {
    }
}
