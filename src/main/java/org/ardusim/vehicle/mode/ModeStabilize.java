package org.ardusim.vehicle.mode;

import org.ardusim.mavlink.CopterMode;
import org.ardusim.vehicle.Vehicle;

/**
 * STABILIZE (0): the sticks set the lean angle (up to ANGLE_MAX) and the yaw rate, the throttle stick the motor
 * thrust directly (mid stick ≈ hover). With no RC override the virtual receiver's throttle is at its minimum,
 * so an armed STABILIZE vehicle stays on the ground or sinks.
 */
public final class ModeStabilize extends Mode {
    ModeStabilize(Vehicle v) {
        super(v);
    }

    @Override
    public CopterMode id() {
        return CopterMode.STABILIZE;
    }

    @Override
    public void run(double dt) {
        if (!v.armed()) {
            v.groundIdle();
            return;
        }
        double thr = v.throttleStick01();
        if (v.landed()) {
            if (thr > 0.55) {
                v.setLanded(false);
            } else {
                v.groundIdle();
                return;
            }
        }
        v.manualLean();
        v.body().verticalFromTarget = false;
        v.body().manualThrustOverWeight = 2 * thr;
        v.target().resetZTo(v.body());
        v.target().resetXYTo(v.body());
    }

    @Override
    public boolean usesPilotThrottle() {
        return true;
    }
}
