package org.ardusim.vehicle.mode;

import org.ardusim.mavlink.CopterMode;
import org.ardusim.vehicle.Vehicle;

/**
 * A flight mode, as in ArduCopter's mode classes: {@link #init} may refuse with a reason, {@link #run} is called at
 * the physics rate while the mode is active, {@link #exit} when it is left; capability questions tell the arming
 * checks and the mode switcher what the mode needs. One instance per vehicle and mode, holding that mode's state.
 */
public abstract class Mode {
    protected final Vehicle v;

    protected Mode(Vehicle v) {
        this.v = v;
    }

    public abstract CopterMode id();

    /** Prepares to take over; returns null when the mode can be entered, else the reason it cannot. */
    public String init() {
        return null;
    }

    /** One physics step of this mode: moves the target and sets up the airframe controller. */
    public abstract void run(double dt);

    public void exit() {
    }

    /** Needs a position estimate (GPS lock) to be entered or armed in. */
    public boolean requiresPosition() {
        return false;
    }

    /** The pilot's throttle stick drives the motors or the climb rate (arming needs the throttle low). */
    public boolean usesPilotThrottle() {
        return false;
    }

    /** Arming is allowed in this mode (from the GCS). */
    public boolean allowsArming() {
        return true;
    }

    /** The mode flies itself (AUTO, GUIDED, RTL, LAND, BRAKE): reported with MAV_MODE_FLAG_GUIDED/AUTO. */
    public boolean isAutopilot() {
        return false;
    }

    /** The mode may take off from the ground by itself while armed (a take-off command or item is in progress). */
    public boolean isTakingOff() {
        return false;
    }

    /** Short state name for logs and snapshots (sub-state for modes that have one). */
    public String state() {
        return id().name();
    }

    @Override
    public String toString() {
        return id().name();
    }
}
