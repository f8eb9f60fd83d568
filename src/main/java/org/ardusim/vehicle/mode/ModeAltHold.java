package org.ardusim.vehicle.mode;

import org.ardusim.mavlink.CopterMode;
import org.ardusim.vehicle.Vehicle;

/**
 * ALT_HOLD (2): sticks set the lean angle as in STABILIZE (so wind drifts the vehicle); the throttle stick sets the
 * climb rate: mid stick (± RC3_DZ) holds the altitude, full up climbs at PILOT_SPEED_UP, low descends at
 * PILOT_SPEED_DN (PILOT_SPEED_UP when 0). Throttle above mid on the ground takes off; so does MAV_CMD_NAV_TAKEOFF
 * when its param3 allows the pilot to navigate (ArduCopter's {@code has_user_takeoff(must_navigate)} is false for
 * ALT_HOLD when param3 = 0), see {@link PilotTakeoff}.
 */
public final class ModeAltHold extends Mode {
    private final PilotTakeoff takeoff;

    ModeAltHold(Vehicle v) {
        super(v);
        takeoff = new PilotTakeoff(v);
    }

    @Override
    public CopterMode id() {
        return CopterMode.ALT_HOLD;
    }

    @Override
    public String init(boolean ignoreChecks) {
        v.target().resetTo(v.body());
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
            } else if (climb > 0) {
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
        if (takeoff.running()) {
            takeoff.climb(climb, dt);
        } else {
            v.target().shapeZToVelocity(climb, v.pilotAccelZ(), v.jerkZ(), dt);
        }
    }

    @Override
    protected boolean hasUserTakeoff(boolean mustNavigate) {
        return !mustNavigate;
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
    public boolean usesPilotThrottle() {
        return true;
    }
}
