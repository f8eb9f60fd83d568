package org.ardusim.vehicle.mode;

import org.ardusim.vehicle.Vehicle;
import org.ardusim.vehicle.dynamics.Target;

/**
 * The descent shared by LAND, RTL's last phase and AUTO's NAV_LAND, as ArduCopter's land_run_*_control: the
 * horizontal target velocity is shaped to zero (the target holds where it stops), the descent rate is LAND_SPEED
 * below LAND_ALT_LOW and above it a square-root approach to LAND_ALT_LOW between LAND_SPEED and LAND_SPEED_HIGH
 * (or WPNAV_SPEED_DN when 0); once the land detector says landed, disarm.
 */
final class LandNav {
    private final Vehicle v;

    LandNav(Vehicle v) {
        this.v = v;
    }

    /** Starts a landing; the target brakes from where it is ({@code atX}, {@code atY} are where that should be). */
    void start(double atX, double atY, boolean holdPosition) {
        // ArduPilot shapes the horizontal target velocity to zero whether or not it has a position estimate
    }

    /** Returns true once landed (disarmed once the motors spooled down, Vehicle.spooledDownAfterLanding). */
    boolean run(double dt) {
        if (v.landed()) {
            if (v.armed() && v.spooledDownAfterLanding()) {
                v.disarm("Land complete");
            }
            v.groundIdle();
            return !v.armed();
        }
        v.flyTarget();
        Target t = v.target();
        t.shapeXYToVelocity(0, 0, v.wpAccel(), v.jerkXY(), dt);
        t.shapeZToVelocity(-v.landDescentSpeed(v.heightAboveGround()), v.accelZ(), v.jerkZ(), dt);
        return false;
    }
}
