package org.ardusim.experiment;

/**
 * What the PC companion may order a real UAV to do at any time, overriding its protocol: the protocol's threads
 * are stopped and its further flight commands refused before the action is sent to the flight controller.
 */
public enum Emergency {
    /** Land where it is (LAND mode). */
    LAND,
    /** Return to launch (RTL mode). */
    RTL,
    /** Give the multicopter back to the pilot's radio: release every RC channel override. */
    RECOVER_CONTROL
}
