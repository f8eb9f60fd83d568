package org.ardusim.vehicle.mode;

import org.ardusim.vehicle.Vehicle;
import org.ardusim.vehicle.dynamics.Target;

/**
 * The user take-off of the pilot modes (ALT_HOLD, LOITER), as ArduCopter's {@code Mode::_TakeOff}: MAV_CMD_NAV_TAKEOFF
 * starts it with a target {@code alt} above where the vehicle stands; on the ground the motors spool up and the
 * throttle ramps ({@link Vehicle#takeoffSpooledUp}) until the land detector lets go; in the air the altitude is shaped
 * toward the target at the pilot's limits (PILOT_SPEED_UP, PILOT_SPEED_DN, PILOT_ACCEL_Z). It stops at the target
 * altitude, or at once when the pilot's stick asks to descend (so with the throttle stick low, as SITL's RC gives it, the
 * vehicle only hops and settles back, as ArduCopter's does). While it runs the mode reports TAKEOFF.
 */
final class PilotTakeoff {
    private final Vehicle v;
    private boolean running;
    private double targetZ;

    PilotTakeoff(Vehicle v) {
        this.v = v;
    }

    /** ArduCopter's {@code takeoff.start}: the target is {@code altM} above the vehicle's altitude now. */
    void start(double altM) {
        running = true;
        targetZ = v.body().z + altM;
    }

    void stop() {
        running = false;
    }

    boolean running() {
        return running;
    }

    /**
     * On the ground: true once the take-off lifts off this step (the vehicle is then flying), false while it spools up
     * on the ground (the airframe is kept at ground idle).
     */
    boolean liftOff(double dt) {
        if (!v.takeoffSpooledUp(dt)) {
            v.groundIdle();
            return false;
        }
        v.setLanded(false);
        v.target().resetTo(v.body());
        return true;
    }

    /** In the air: the vertical target of this step, given the pilot's climb rate (m/s). */
    void climb(double pilotClimbMps, double dt) {
        Target t = v.target();
        double up = v.param(Vehicle.P_PILOT_SPEED_UP) / 100.0;
        double down = v.param(Vehicle.P_PILOT_SPEED_DN) > 0 ? v.param(Vehicle.P_PILOT_SPEED_DN) / 100.0 : up;
        t.shapeZToAltitude(targetZ, up, down, v.pilotAccelZ(), v.jerkZ(), dt);
        // ArduCopter stops at 99.9 % of the climb, where its overshoot-free shaping has also stopped; ours may
        // still move there, so it stops once the target has settled at the take-off altitude
        if (pilotClimbMps < 0 || (Math.abs(targetZ - t.pz) < 0.02 && Math.abs(t.vz) < 0.05)) {
            running = false;
        }
    }
}
