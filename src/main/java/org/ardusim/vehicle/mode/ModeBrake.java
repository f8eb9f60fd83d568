package org.ardusim.vehicle.mode;

import org.ardusim.mavlink.CopterMode;
import org.ardusim.vehicle.Vehicle;
import org.ardusim.vehicle.dynamics.Target;

/** BRAKE (17): stop as fast as allowed (7.5 m/s², ArduCopter's brake rate), then hold position and altitude. */
public final class ModeBrake extends Mode {
    static final double BRAKE_DECEL = 7.5;
    private boolean stopped;
    private double hx, hy, hz;

    ModeBrake(Vehicle v) {
        super(v);
    }

    @Override
    public CopterMode id() {
        return CopterMode.BRAKE;
    }

    @Override
    public String init(boolean ignoreChecks) {
        v.target().resetTo(v.body());
        stopped = false;
        return null;
    }

    @Override
    public void run(double dt) {
        if (!v.armed() || v.landed()) {
            v.groundIdle();
            return;
        }
        v.flyTarget();
        Target t = v.target();
        if (!stopped) {
            t.shapeXYToVelocity(0, 0, BRAKE_DECEL, 4 * BRAKE_DECEL, dt);
            t.shapeZToVelocity(0, v.accelZ() * 2, v.jerkZ() * 2, dt);
            if (Math.hypot(t.vx, t.vy) < 0.05 && Math.abs(t.vz) < 0.05) {
                stopped = true;
                hx = t.px;
                hy = t.py;
                hz = t.pz;
            }
        } else {
            t.shapeXYToPosition(hx, hy, v.wpSpeed(), v.wpAccel(), v.jerkXY(), dt);
            t.shapeZToAltitude(hz, v.climbSpeed(), v.descentSpeed(), v.accelZ(), v.jerkZ(), dt);
        }
    }

    @Override
    public boolean requiresPosition() {
        return true;
    }

    @Override
    public boolean allowsArming() {
        return false;
    }

    @Override
    public boolean isAutopilot() {
        return true;
    }
}
