package org.ardusim.vehicle.mode;

import org.ardusim.vehicle.Vehicle;

/**
 * Return to launch, shared by RTL and AUTO's NAV_RETURN_TO_LAUNCH. Return altitude: at least RTL_ALT (plus
 * RTL_CLIMB_MIN), but within RTL_CONE_SLOPE × distance of home it is not raised above the current altitude (so a
 * vehicle already near home returns at its altitude); never below the current altitude. Phases: climb (vertical
 * leg), return (horizontal leg at RTL_SPEED or WPNAV_SPEED), loiter over home for RTL_LOIT_TIME, then either a
 * descent to RTL_ALT_FINAL (and hover there) or a landing with disarm.
 */
final class RtlNav {
    enum State { CLIMB, RETURN, LOITER, FINAL_DESCENT, LAND, DONE }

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
        double z = v.body().z;
        double dist = Math.hypot(v.body().x - v.homeX(), v.body().y - v.homeY());
        double rtlAlt = v.param(Vehicle.P_RTL_ALT) / 100.0;
        double target = rtlAlt <= 0 ? z - v.homeZ() : Math.max(rtlAlt, z - v.homeZ() + v.param(Vehicle.P_RTL_CLIMB_MIN) / 100.0);
        double slope = v.param(Vehicle.P_RTL_CONE_SLOPE);
        double cur = z - v.homeZ();
        if (slope > 0) {
            slope = Math.max(0.5, slope);
            target = Math.max(cur, Math.min(target, Math.max(dist * slope, cur)));
        }
        returnZ = v.homeZ() + Math.max(target, cur);
        if (v.landed()) {
            state = State.LAND;
            land.start(v.body().x, v.body().y, true);
            return;
        }
        state = State.CLIMB;
        v.target().resetTo(v.body());
        wp.startFromStop(v.target().px, v.target().py, returnZ);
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
                if (wp.finished()) {
                    state = State.RETURN;
                    v.withRtlSpeed(true);
                    wp.startFromStop(v.homeX(), v.homeY(), returnZ);
                }
                return false;
            case RETURN:
                v.flyTarget();
                wp.update(dt);
                if (v.param(Vehicle.P_WP_YAW_BEHAVIOR) == 1 || v.param(Vehicle.P_WP_YAW_BEHAVIOR) == 3) {
                    double b = wp.legBearingDeg();
                    if (!Double.isNaN(b) && wp.remaining() > 2) {
                        v.autoYaw(b);
                    }
                }
                if (wp.finished()) {
                    v.withRtlSpeed(false);
                    state = State.LOITER;
                    loiterS = 0;
                }
                return false;
            case LOITER:
                v.flyTarget();
                v.target().shapeXYToPosition(v.homeX(), v.homeY(), v.wpSpeed(), v.wpAccel(), v.jerkXY(), dt);
                v.target().shapeZToAltitude(returnZ, v.climbSpeed(), v.descentSpeed(), v.accelZ(), v.jerkZ(), dt);
                loiterS += dt;
                if (loiterS * 1000 >= v.param(Vehicle.P_RTL_LOIT_TIME)) {
                    double fin = v.param(Vehicle.P_RTL_ALT_FINAL) / 100.0;
                    if (fin > 0 && fin < returnZ - v.homeZ()) {
                        state = State.FINAL_DESCENT;
                    } else {
                        state = State.LAND;
                        land.start(v.homeX(), v.homeY(), true);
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
        v.withRtlSpeed(false);
        state = State.DONE;
    }
}
