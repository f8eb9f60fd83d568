package org.ardusim.vehicle.mode;

import org.ardusim.mavlink.CopterMode;
import org.ardusim.vehicle.Vehicle;
import org.ardusim.vehicle.dynamics.Target;

/**
 * LOITER (5): holds position against the wind; roll/pitch sticks command a horizontal velocity up to LOIT_SPEED
 * (accelerating at LOIT_ACC_MAX), centred sticks brake at LOIT_BRK_ACCEL and hold where it stopped. The throttle
 * stick sets the climb rate as in ALT_HOLD (low stick descends, mid holds). MAV_CMD_NAV_TAKEOFF takes off whatever
 * its param3 (ArduCopter's LOITER always has a user take-off), see {@link PilotTakeoff}.
 */
public final class ModeLoiter extends Mode {
    private final PilotTakeoff takeoff;
    private double hx, hy;
    private boolean holding;

    ModeLoiter(Vehicle v) {
        super(v);
        takeoff = new PilotTakeoff(v);
    }

    @Override
    public CopterMode id() {
        return CopterMode.LOITER;
    }

    @Override
    public String init(boolean ignoreChecks) {
        v.target().resetTo(v.body());
        holding = false;
        takeoff.stop();
        return null;
    }

    @Override
    public void exit() {
        takeoff.stop();
    }

    @Override
    public void run(double dt) {
        if (!v.armed()) {
            takeoff.stop();
            v.groundIdle();
            return;
        }
        double climb = v.pilotClimbRate();
        if (v.landed()) {
            if (takeoff.running()) {
                if (!takeoff.liftOff(dt)) {
                    return;
                }
                holding = false;
            } else if (climb > 0) {
                v.setLanded(false);
                v.target().resetTo(v.body());
                holding = false;
            } else {
                v.groundIdle();
                return;
            }
        }
        v.flyTarget();
        Target t = v.target();
        double fwd = v.pitchStick();   // -1..1, forward positive
        double right = v.rollStick();  // -1..1, right positive
        if (Math.abs(fwd) > 0.02 || Math.abs(right) > 0.02) {
            double h = Math.toRadians(v.body().yawDeg);
            double speed = v.param(Vehicle.P_LOIT_SPEED) / 100.0;
            double wx = speed * (fwd * Math.cos(h) - right * Math.sin(h));
            double wy = speed * (fwd * Math.sin(h) + right * Math.cos(h));
            t.shapeXYToVelocity(wx, wy, v.param(Vehicle.P_LOIT_ACC_MAX) / 100.0, v.jerkXY() * 2, dt);
            holding = false;
        } else if (!holding) {
            t.shapeXYToVelocity(0, 0, v.param(Vehicle.P_LOIT_BRK_ACCEL) / 100.0, v.jerkXY(), dt);
            if (Math.hypot(t.vx, t.vy) < 0.05) {
                holding = true;
                hx = t.px;
                hy = t.py;
            }
        } else {
            t.shapeXYToPosition(hx, hy, v.wpSpeed(), v.wpAccel(), v.jerkXY(), dt);
        }
        if (takeoff.running()) {
            takeoff.climb(climb, dt);
        } else {
            t.shapeZToVelocity(climb, v.pilotAccelZ(), v.jerkZ(), dt);
        }
    }

    @Override
    protected boolean hasUserTakeoff(boolean mustNavigate) {
        return true;
    }

    @Override
    protected boolean doUserTakeoffStart(double altM) {
        takeoff.start(altM);
        return true;
    }

    @Override
    public boolean isTakingOff() {
        return takeoff.running();
    }

    @Override
    public boolean requiresPosition() {
        return true;
    }

    @Override
    public boolean runsPositionController() {
        return true;
    }

    @Override
    public boolean usesPilotThrottle() {
        return true;
    }
}
