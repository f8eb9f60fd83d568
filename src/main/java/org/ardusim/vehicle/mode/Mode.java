package org.ardusim.vehicle.mode;

import org.ardusim.mavlink.CopterMode;
import org.ardusim.vehicle.Vehicle;

/**
 * A flight mode, as in ArduCopter's mode classes: {@link #init} may refuse with a reason, {@link #run} is called at
 * the physics rate while the mode is active, {@link #exit} when it is left; capability questions tell the arming
 * checks and the mode switcher what the mode needs. One instance per vehicle and mode, holding that mode's state.
 *
 * <p>The GCS side reaches a mode only through the hooks ArduCopter gives its modes, never by downcasting: a user
 * take-off ({@link #doUserTakeoff}, ArduCopter's {@code do_user_takeoff}), guided-type targets for modes that
 * {@link #inGuidedMode} ({@link #setDestination}, {@link #setVelocity}, {@link #setDestinationAltitude}), speed
 * changes ({@link #setSpeedXY}, {@link #setSpeedUp}, {@link #setSpeedDown}) and the mission events
 * ({@link #missionCurrentChanged}, {@link #missionReplaced}). A mode that does not support a hook refuses it, as
 * ArduCopter's base class does (the caller answers MAV_RESULT_FAILED, or ignores a target message).
 */
public abstract class Mode {
    protected final Vehicle v;

    protected Mode(Vehicle v) {
        this.v = v;
    }

    public abstract CopterMode id();

    /**
     * Prepares to take over; returns null when the mode can be entered, else the reason it cannot (ArduCopter's
     * words: "init failed" for most). {@code ignoreChecks} is true while disarmed: ArduCopter then lets any mode be
     * entered and leaves the checks to arming.
     */
    public String init(boolean ignoreChecks) {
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

    /** The mode's own controller holds a horizontal position target (ArduCopter's position controller runs): the
     * heartbeat then carries MAV_MODE_FLAG_GUIDED_ENABLED. */
    public boolean runsPositionController() {
        return isAutopilot();
    }

    /** EXTENDED_SYS_STATE says LANDING while this is true (ArduCopter's {@code is_landing}). */
    public boolean isLanding() {
        return false;
    }

    // ---------------------------------------------------------------- hooks (ArduCopter's Mode virtuals)

    /** This mode accepts MAV_CMD_NAV_TAKEOFF (ArduCopter's {@code has_user_takeoff}). */
    protected boolean hasUserTakeoff(boolean mustNavigate) {
        return false;
    }

    /** Starts the climb of a user take-off once the common checks passed; false when the mode cannot. */
    protected boolean doUserTakeoffStart(double altM) {
        return false;
    }

    /**
     * MAV_CMD_NAV_TAKEOFF to {@code altM} above home, with ArduCopter's checks: armed, on the ground, a mode with a
     * user take-off, a target above the vehicle. True when the climb started (the caller answers ACCEPTED), false
     * otherwise (FAILED, with no text, as ArduCopter).
     */
    public final boolean doUserTakeoff(double altM, boolean mustNavigate) {
        if (!v.armed() || !v.landed() || !hasUserTakeoff(mustNavigate)) {
            return false;
        }
        if (v.homeZ() + altM <= v.body().z) {
            return false;
        }
        return doUserTakeoffStart(altM);
    }

    /** Guided-type targets (SET_POSITION_TARGET_*, DO_REPOSITION, MISSION_ITEM current 2/3) go to this mode. */
    public boolean inGuidedMode() {
        return false;
    }

    /** A position target (local metres, z up from the local origin); false when refused. */
    public boolean setDestination(double x, double y, double z) {
        return false;
    }

    /** A velocity target (m/s north, east, up); false when refused. */
    public boolean setVelocity(double vx, double vy, double vz) {
        return false;
    }

    /** Only the altitude of the position target (MISSION_ITEM current = 3); false when refused. */
    public boolean setDestinationAltitude(double z) {
        return false;
    }

    /** The mode navigates at WPNAV speeds that DO_CHANGE_SPEED may change (ArduCopter: AUTO, GUIDED, RTL). */
    protected boolean hasNavigationSpeeds() {
        return false;
    }

    /** DO_CHANGE_SPEED ground (or air) speed, m/s, until the mode is left; false when it has no navigation speed. */
    public boolean setSpeedXY(double speedMps) {
        if (hasNavigationSpeeds()) {
            v.overrideSpeedXY(speedMps);
        }
        return hasNavigationSpeeds();
    }

    /** DO_CHANGE_SPEED climb speed, m/s. */
    public boolean setSpeedUp(double speedMps) {
        if (hasNavigationSpeeds()) {
            v.overrideSpeedUp(speedMps);
        }
        return hasNavigationSpeeds();
    }

    /** DO_CHANGE_SPEED descent speed, m/s. */
    public boolean setSpeedDown(double speedMps) {
        if (hasNavigationSpeeds()) {
            v.overrideSpeedDown(speedMps);
        }
        return hasNavigationSpeeds();
    }

    /** MISSION_SET_CURRENT (or MISSION_START with a first item) chose {@code seq} while this mode is active. */
    public void missionCurrentChanged(int seq) {
    }

    /** A new mission was installed while this mode is active. */
    public void missionReplaced() {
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
