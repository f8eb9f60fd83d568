package org.ardusim.copter;

import org.ardusim.mavlink.CopterMode;

/**
 * Events of one UAV. Called on the link loop thread: implementations must be fast, never block, never
 * throw (a thrown exception is logged and swallowed) and never wait on a Copter call; hand work to your
 * own thread (e.g. complete a future or offer to a queue).
 */
public interface CopterListener {
    /** The vehicle reports MISSION_ITEM_REACHED for {@code seq}. */
    default void onWaypointReached(int uavId, int seq) {
    }

    /** The flight mode changed ({@code previous} null on the first heartbeat). */
    default void onModeChanged(int uavId, CopterMode previous, CopterMode current) {
    }

    /** The link was declared lost: every pending command failed with LINK_LOST. */
    default void onLinkLost(int uavId, String reason) {
    }

    /** Heartbeats flow again after a loss (or for the first time). */
    default void onLinkUp(int uavId) {
    }

    /**
     * The vehicle's HEARTBEAT arrived (ArduPilot sends one per second of its own time, and one more at each mode
     * change).
     */
    default void onHeartbeat(int uavId) {
    }

    /**
     * The vehicle's own clock, read off each GLOBAL_POSITION_INT (5 Hz): its {@code time_boot_ms}, milliseconds since
     * it booted in its own time (SITL's runs at its {@code --speedup}, the embedded vehicle's on the experiment clock).
     * How fast it advances against the wall clock is how fast the vehicle really runs: the run's clock pacer and
     * its {@code vehicle clocks} line measure so.
     */
    default void onVehicleTime(int uavId, long timeBootMs) {
    }

    /** The vehicle sent a STATUSTEXT (e.g. "PreArm: ...", "EKF3 IMU0 is using GPS"). */
    default void onStatusText(int uavId, int severity, String text) {
    }

    /** The Controller's state machine moved (debugging, state histories in tests). */
    default void onStateChanged(int uavId, ControllerState from, ControllerState to) {
    }
}
