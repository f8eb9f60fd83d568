package org.ardusim.vehicle.mode;

import org.ardusim.mavlink.CopterMode;
import org.ardusim.vehicle.Vehicle;
import org.ardusim.vehicle.dynamics.Target;

/**
 * GUIDED (4): flies what the GCS asks: a take-off (MAV_CMD_NAV_TAKEOFF), a position (SET_POSITION_TARGET_*,
 * DO_REPOSITION, MISSION_ITEM with current = 2) reached with position-controller shaping (PSC_JERK_XY, WPNAV_ACCEL,
 * WPNAV_SPEED, WPNAV_SPEED_UP/DN), or a velocity that stops after GUID_TIMEOUT without an update. Targets sent
 * while landed are ignored (as ArduCopter: a landed GUIDED vehicle needs a take-off first).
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
        if (v.landed()) {
            sub = SubMode.IDLE;
        } else {
            sub = SubMode.POS;
            stoppingPoint();
        }
        return null;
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
                t.shapeXYToPosition(tx, ty, v.wpSpeed(), v.wpAccel(), v.jerkXY(), dt);
                t.shapeZToAltitude(tz, v.climbSpeed(), v.descentSpeed(), v.accelZ(), v.jerkZ(), dt);
                if (Math.abs(t.pz - tz) < 0.02 && Math.abs(t.vz) < 0.05) {
                    sub = SubMode.POS;
                }
                break;
            case POS:
                if (v.landed()) {
                    sub = SubMode.IDLE;
                    v.groundIdle();
                    break;
                }
                v.flyTarget();
                t.shapeXYToPosition(tx, ty, v.wpSpeed(), v.wpAccel(), v.jerkXY(), dt);
                t.shapeZToAltitude(tz, v.climbSpeed(), v.descentSpeed(), v.accelZ(), v.jerkZ(), dt);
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
                t.shapeZToVelocity(Math.max(-v.descentSpeed(), Math.min(v.climbSpeed(), wvz)), v.accelZ(), v.jerkZ(), dt);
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
            sub = SubMode.POS;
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
            sub = SubMode.POS;
        }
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
        wvx = vx;
        wvy = vy;
        wvz = vz;
        velocityAgeS = 0;
        sub = SubMode.VELOCITY;
        return true;
    }

    @Override
    protected boolean hasNavigationSpeeds() {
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
