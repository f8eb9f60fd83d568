package org.ardusim.vehicle.mode;

import org.ardusim.mavlink.CopterMode;
import org.ardusim.vehicle.Vehicle;
import org.ardusim.vehicle.dynamics.Target;

/**
 * GUIDED (4): flies what the GCS asks: a take-off (MAV_CMD_NAV_TAKEOFF), a position (SET_POSITION_TARGET_*,
 * DO_REPOSITION, MISSION_ITEM with current = 2) reached with position-controller shaping (PSC_JERK_XY, WPNAV_ACCEL,
 * and the controller's speed limits), or a velocity that stops after GUID_TIMEOUT without an update. Targets sent
 * while landed are ignored (as ArduCopter: a landed GUIDED vehicle needs a take-off first).
 *
 * <p>Speeds, as ArduCopter 4.7 with GUID_OPTIONS 0 (position targets go to its position controller, not to the
 * waypoint navigator): the controller's limits are read from WPNAV_SPEED, WPNAV_SPEED_UP and WPNAV_SPEED_DN when the
 * mode starts and each time the sub-mode changes to positions or velocities ({@code pva_control_start}); a
 * DO_CHANGE_SPEED sets them ({@code set_speed_xy_cms} and its climb and descent twins) until the next such change. So
 * a speed change made while a position target is flown applies to it and to the position targets after it, while
 * one made before the first position target (after entering GUIDED, a take-off or a velocity target) is dropped by
 * that target, and a WPNAV_SPEED changed in flight applies only from the next sub-mode change. Checked on SITL.
 */
public final class ModeGuided extends Mode {
    /** Guided sub-modes, as ArduCopter's. */
    public enum SubMode { IDLE, TAKEOFF, POS, VELOCITY }

    private static final String[] STATES = java.util.Arrays.stream(SubMode.values())
            .map(x -> "GUIDED/" + x).toArray(String[]::new);
    private SubMode sub = SubMode.IDLE;
    private double tx, ty, tz;
    private double wvx, wvy, wvz;
    private double velocityAgeS;
    /** POS entered by a position target (ArduCopter's Pos sub-mode), not the hold at the stopping point. */
    private boolean targeted;
    /** The position controller's limits, m/s. */
    private double speedXYMps, climbMps, descentMps;

    ModeGuided(Vehicle v) {
        super(v);
    }

    @Override
    public CopterMode id() {
        return CopterMode.GUIDED;
    }

    @Override
    public String init(boolean ignoreChecks) {
        v.target().resetTo(v.body());
        controllerStart();
        targeted = false;
        if (v.landed()) {
            sub = SubMode.IDLE;
        } else {
            sub = SubMode.POS;
            stoppingPoint();
        }
        return null;
    }

    /** ArduCopter's {@code pva_control_start}: the position controller's limits from the parameters. */
    private void controllerStart() {
        speedXYMps = v.param(Vehicle.P_WPNAV_SPEED) / 100.0;
        climbMps = v.param(Vehicle.P_WPNAV_SPEED_UP) / 100.0;
        descentMps = v.param(Vehicle.P_WPNAV_SPEED_DN) / 100.0;
    }

    private void stoppingPoint() {
        Target t = v.target();
        double sp = Math.hypot(t.vx, t.vy);
        double a = v.wpAccel();
        double d = sp * sp / (2 * a);
        tx = t.px + (sp > 0.01 ? t.vx / sp * d : 0);
        ty = t.py + (sp > 0.01 ? t.vy / sp * d : 0);
        tz = t.pz;
    }

    @Override
    public void run(double dt) {
        if (!v.armed()) {
            sub = SubMode.IDLE;
            v.groundIdle();
            return;
        }
        Target t = v.target();
        switch (sub) {
            case IDLE:
                if (v.landed()) {
                    v.groundIdle();
                } else {
                    sub = SubMode.POS;
                    targeted = false;
                    stoppingPoint();
                }
                break;
            case TAKEOFF:
                if (v.landed()) {
                    // ArduCopter's auto take-off: on the ground (ON_GROUND) until the motors spooled up and the
                    // throttle ramp lifts it
                    if (!v.takeoffSpooledUp(dt)) {
                        v.groundIdle();
                        break;
                    }
                    v.setLanded(false);
                    v.target().resetTo(v.body());
                }
                v.flyTarget();
                t.shapeXYToPosition(tx, ty, speedXYMps, v.wpAccel(), v.jerkXY(), dt);
                t.shapeZToAltitude(tz, climbMps, descentMps, v.accelZ(), v.jerkZ(), dt);
                if (Math.abs(t.pz - tz) < 0.02 && Math.abs(t.vz) < 0.05) {
                    sub = SubMode.POS;
                    targeted = false;
                }
                break;
            case POS:
                if (v.landed()) {
                    sub = SubMode.IDLE;
                    v.groundIdle();
                    break;
                }
                v.flyTarget();
                t.shapeXYToPosition(tx, ty, speedXYMps, v.wpAccel(), v.jerkXY(), dt);
                t.shapeZToAltitude(tz, climbMps, descentMps, v.accelZ(), v.jerkZ(), dt);
                if (Math.hypot(tx - v.body().x, ty - v.body().y) > 2) {
                    v.autoYaw(Math.toDegrees(Math.atan2(ty - v.body().y, tx - v.body().x)));
                }
                break;
            case VELOCITY:
                if (v.landed()) {
                    sub = SubMode.IDLE;
                    v.groundIdle();
                    break;
                }
                velocityAgeS += dt;
                if (velocityAgeS > v.param(Vehicle.P_GUID_TIMEOUT)) {
                    wvx = wvy = wvz = 0;
                }
                v.flyTarget();
                t.shapeXYToVelocity(wvx, wvy, v.wpAccel(), v.jerkXY(), dt);
                t.shapeZToVelocity(Math.max(-descentMps, Math.min(climbMps, wvz)), v.accelZ(), v.jerkZ(), dt);
                if (Math.hypot(wvx, wvy) > 0.5) {
                    v.autoYaw(Math.toDegrees(Math.atan2(wvy, wvx)));
                }
                break;
            default:
                break;
        }
    }

    @Override
    protected boolean hasUserTakeoff(boolean mustNavigate) {
        return true;
    }

    /** The climb of MAV_CMD_NAV_TAKEOFF to {@code altM} above home, straight up from where the vehicle stands. */
    @Override
    protected boolean doUserTakeoffStart(double altM) {
        v.target().resetTo(v.body());
        tx = v.body().x;
        ty = v.body().y;
        tz = v.homeZ() + Math.max(altM, 1.0);
        sub = SubMode.TAKEOFF;
        return true;
    }

    @Override
    public boolean inGuidedMode() {
        return true;
    }

    /**
     * A position target (local metres, z up from the local origin). Accepted whatever the vehicle does, as
     * ArduCopter's {@code set_destination}: on the ground it is kept but not flown (a take-off comes first).
     */
    @Override
    public boolean setDestination(double x, double y, double z) {
        v.clearYawOverride(); // as set_destination without a yaw: the automatic yaw again (a given yaw follows)
        if (sub == SubMode.VELOCITY) {
            v.target().ax = v.target().ay = 0;
        }
        tx = x;
        ty = y;
        tz = z;
        if (v.armed() && !v.landed()) {
            // a destination during take-off replaces the take-off (flown in 3-D from where the vehicle is)
            enterPos();
        }
        return true;
    }

    /** Changes only the altitude of the current position target (MISSION_ITEM current = 3). */
    @Override
    public boolean setDestinationAltitude(double z) {
        if (!v.armed() || v.landed()) {
            return false;
        }
        if (sub != SubMode.POS) {
            stoppingPoint();
        }
        enterPos();
        tz = z;
        return true;
    }

    /** A velocity target (m/s north, east, up); ignored on the ground, as ArduCopter's landed velocity control. */
    @Override
    public boolean setVelocity(double vx, double vy, double vz) {
        if (!v.armed() || v.landed()) {
            return false;
        }
        v.clearYawOverride();
        if (sub != SubMode.VELOCITY) {
            controllerStart();
        }
        targeted = false;
        wvx = vx;
        wvy = vy;
        wvz = vz;
        velocityAgeS = 0;
        sub = SubMode.VELOCITY;
        return true;
    }

    /** A position target flown: the Pos sub-mode, whose start re-reads the controller's limits. */
    private void enterPos() {
        if (sub != SubMode.POS || !targeted) {
            controllerStart();
        }
        sub = SubMode.POS;
        targeted = true;
    }

    @Override
    protected boolean hasNavigationSpeeds() {
        return true;
    }

    /** DO_CHANGE_SPEED: the position controller's horizontal limit until the sub-mode next changes. */
    @Override
    public boolean setSpeedXY(double speedMps) {
        speedXYMps = speedMps;
        return true;
    }

    @Override
    public boolean setSpeedUp(double speedMps) {
        climbMps = speedMps;
        return true;
    }

    @Override
    public boolean setSpeedDown(double speedMps) {
        descentMps = speedMps;
        return true;
    }

    public SubMode subMode() {
        return sub;
    }

    @Override
    public String state() {
        return STATES[sub.ordinal()];
    }

    @Override
    public boolean requiresPosition() {
        return true;
    }

    @Override
    public boolean isAutopilot() {
        return true;
    }

    @Override
    public boolean isTakingOff() {
        return sub == SubMode.TAKEOFF;
    }
}
