package org.ardusim.experiment.config;

/** Which flight controllers the simulated UAVs run (key {@code uavs.backend}). */
public enum Backend {
    /** The built-in virtual ArduCopter of the {@code vehicle} package, one physics loop for all UAVs. */
    EMBEDDED,
    /** One real ArduPilot SITL {@code arducopter} process per UAV (key {@code uavs.sitlBinary} names it). */
    SITL
}
