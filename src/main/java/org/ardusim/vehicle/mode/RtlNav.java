package org.ardusim.vehicle.mode;

import org.ardusim.vehicle.Vehicle;
import org.ardusim.vehicle.dynamics.Target;

/**
 * Return to launch, shared by RTL and AUTO's NAV_RETURN_TO_LAUNCH, as ArduCopter's mode_rtl:
 *
 * <ul>
 *   <li>the waypoint controller starts at the stopping point at RTL_SPEED (0: WPNAV_SPEED);</li>
 *   <li>return altitude: at least RTL_ALT and the current altitude + RTL_CLIMB_MIN (at least 0.3 m), but with
 *       RTL_CONE_SLOPE ≥ 0.5 no higher than slope × distance home (nor below that minimum); never below the current
 *       altitude;</li>
 *   <li>climb: a vertical leg to the return altitude, planned through into the return leg (one fast waypoint);</li>
 *   <li>return: a straight leg home at the return altitude;</li>
 *   <li>loiter over home for RTL_LOIT_TIME, then a landing with disarm ({@link LandNav}), or with RTL_ALT_FINAL a
 *       descent to that altitude and a hover.</li>
 * </ul>
 */
final class RtlNav {
    enum State { CLIMB, RETURN, LOITER, FINAL_DESCENT, LAND, DONE }

    private static final double RTL_ALT_MIN_M = 0.3;
    private static final double CONE_SLOPE_MIN = 0.5;

    private final Vehicle v;
    private final WpNav wp;
    private final LandNav land;
    private State state = State.DONE;
    private double returnZ;
    private double loiterS;

    RtlNav(Vehicle v, WpNav wp) {
        this.v = v;
        this.wp = wp;
        this.land = new LandNav(v);
    }

    void start() {
        if (v.landed()) {
            state = State.LAND;
            land.start(v.body().x, v.body().y, true);
            return;
        }
        double speed = v.param(Vehicle.P_RTL_SPEED) / 100.0;
        wp.init(speed);
        Target t = v.target();
        // build the path from the stopping point (where init left the target)
        double sx = t.px;
        double sy = t.py;
        double cur = v.body().z - v.homeZ();
        double minAlt = Math.max(RTL_ALT_MIN_M, cur + Math.max(0, v.param(Vehicle.P_RTL_CLIMB_MIN) / 100.0));
        double alt = Math.max(0, Math.max(v.param(Vehicle.P_RTL_ALT) / 100.0, minAlt));
        double slope = v.param(Vehicle.P_RTL_CONE_SLOPE);
        if (slope >= CONE_SLOPE_MIN) {
            double dist = Math.hypot(v.homeX() - sx, v.homeY() - sy);
            alt = Math.min(alt, Math.max(dist * slope, minAlt));
        }
        alt = Math.max(alt, cur);
        returnZ = v.homeZ() + alt;
        wp.setDestination(sx, sy, returnZ);
        wp.setDestinationNext(v.homeX(), v.homeY(), returnZ);
        state = State.CLIMB;
    }

    State state() {
        return state;
    }

    /** Returns true once the RTL is over (landed and disarmed, or hovering at RTL_ALT_FINAL). */
    boolean run(double dt) {
        switch (state) {
            case CLIMB:
                v.flyTarget();
                wp.update(dt);
                if (wp.reached()) {
                    state = State.RETURN;
                    wp.setDestination(v.homeX(), v.homeY(), returnZ);
                }
                return false;
            case RETURN:
                v.flyTarget();
                wp.update(dt);
                int beh = (int) v.param(Vehicle.P_WP_YAW_BEHAVIOR);
                if ((beh == 1 || beh == 3) && wp.distanceToDestination() > 2) {
                    v.autoYaw(wp.bearingToDestinationDeg());
                }
                if (wp.reached()) {
                    state = State.LOITER;
                    loiterS = 0;
                }
                return false;
            case LOITER:
                v.flyTarget();
                wp.update(dt);
                loiterS += dt;
                if (loiterS * 1000 >= v.param(Vehicle.P_RTL_LOIT_TIME)) {
                    double fin = v.param(Vehicle.P_RTL_ALT_FINAL) / 100.0;
                    if (fin > 0) {
                        state = State.FINAL_DESCENT;
                    } else {
                        state = State.LAND;
                        wp.stop();
                        land.start(v.target().px, v.target().py, true);
                    }
                }
                return false;
            case FINAL_DESCENT:
                v.flyTarget();
                v.target().shapeXYToPosition(v.homeX(), v.homeY(), v.wpSpeed(), v.wpAccel(), v.jerkXY(), dt);
                v.target().shapeZToAltitude(v.homeZ() + v.param(Vehicle.P_RTL_ALT_FINAL) / 100.0, v.climbSpeed(),
                        v.descentSpeed(), v.accelZ(), v.jerkZ(), dt);
                return true;
            case LAND:
                if (land.run(dt)) {
                    state = State.DONE;
                    return true;
                }
                return false;
            default:
                v.groundIdle();
                return true;
        }
    }

    void stop() {
        state = State.DONE;
    }
}
