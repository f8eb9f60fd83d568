package org.ardusim.vehicle.mode;

import org.ardusim.mavlink.CopterMode;
import org.ardusim.vehicle.Vehicle;

/**
 * ALT_HOLD (2): sticks set the lean angle as in STABILIZE (so wind drifts the vehicle); the throttle stick sets the
 * climb rate: mid stick (± RC3_DZ) holds the altitude, full up climbs at PILOT_SPEED_UP, low descends at
 * PILOT_SPEED_DN (PILOT_SPEED_UP when 0). Throttle above mid on the ground takes off.
 */
public final class ModeAltHold extends Mode {
    ModeAltHold(Vehicle v) {
        super(v);
    }

    @Override
    public CopterMode id() {
        return CopterMode.ALT_HOLD;
    }

    @Override
    public String init(boolean ignoreChecks) {
        v.target().resetTo(v.body());
        return null;
    }

    @Override
    public void run(double dt) {
        if (!v.armed()) {
            v.groundIdle();
            return;
        }
        double climb = v.pilotClimbRate();
        if (v.landed()) {
            if (climb > 0) {
                v.setLanded(false);
                v.target().resetTo(v.body());
            } else {
                v.groundIdle();
                return;
            }
        }
        v.flyTarget();
        v.manualLean();
        v.target().resetXYTo(v.body());
        v.target().shapeZToVelocity(climb, v.pilotAccelZ(), v.jerkZ(), dt);
    }

    @Override
    public boolean usesPilotThrottle() {
        return true;
    }
}
