package org.ardusim.vehicle.mode;

import org.ardusim.vehicle.Vehicle;
import org.ardusim.vehicle.dynamics.Target;

/**
 * The descent shared by LAND, RTL's last phase and AUTO's NAV_LAND: hold the horizontal position and descend at
 * LAND_SPEED_HIGH (or WPNAV_SPEED_DN when 0) above LAND_ALT_LOW, LAND_SPEED below it; once the land detector says
 * landed, disarm.
 */
final class LandNav {
    private final Vehicle v;
    private double x, y;
    private boolean holdXY;

    LandNav(Vehicle v) {
        this.v = v;
    }

    void start(double atX, double atY, boolean holdPosition) {
        x = atX;
        y = atY;
        holdXY = holdPosition;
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
        if (holdXY) {
            t.shapeXYToPosition(x, y, v.wpSpeed(), v.wpAccel(), v.jerkXY(), dt);
        } else {
            t.shapeXYToVelocity(0, 0, v.wpAccel(), v.jerkXY(), dt);
        }
        t.shapeZToVelocity(-v.landDescentSpeed(v.heightAboveGround()), v.accelZ(), v.jerkZ(), dt);
        return false;
    }
}
