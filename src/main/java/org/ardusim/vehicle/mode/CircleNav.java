package org.ardusim.vehicle.mode;

import org.ardusim.vehicle.Vehicle;
import org.ardusim.vehicle.dynamics.Target;
import org.ardusim.vehicle.param.ParamTable;

/**
 * Circling a centre, as ArduPilot's AC_Circle (AUTO's NAV_LOITER_TURNS): a point runs round the circle and the
 * position controller's target is shaped after it (square-root position shaping, so the airframe follows slightly
 * inside and behind the point); the altitude holds.
 *
 * <ul>
 *   <li>angular speed: CIRCLE_RATE (deg/s, sign = direction, positive clockwise seen from above), at most
 *       min(WPNAV_SPEED, sqrt(WPNAV_ACCEL·r/2)) / r;</li>
 *   <li>angular acceleration: max(WPNAV_ACCEL / r, 2 deg/s²), from rest at the start;</li>
 *   <li>the point starts at the bearing of the target from the centre;</li>
 *   <li>the heading faces the centre (CIRCLE_OPTIONS without FACE_DIRECTION_OF_TRAVEL).</li>
 * </ul>
 * Mutable, owned by one vehicle mode; no allocation.
 */
final class CircleNav {
    static final int P_CIRCLE_RATE = ParamTable.standard().require("CIRCLE_RATE");
    static final int P_CIRCLE_RADIUS = ParamTable.standard().require("CIRCLE_RADIUS");
    static final int P_CIRCLE_OPTIONS = ParamTable.standard().require("CIRCLE_OPTIONS");
    private static final double ANGULAR_ACCEL_MIN_RADSS = Math.toRadians(2.0);
    private static final int FACE_DIRECTION_OF_TRAVEL = 2;

    private final Vehicle v;
    private double cx, cy, cz;
    private double radiusM;
    private double rateDegS;
    private double angleRad;
    private double angleTotalRad;
    private double omega;
    private double omegaMax;
    private double alpha;
    private double yawDeg;

    CircleNav(Vehicle v) {
        this.v = v;
    }

    /** Centre, radius (0: CIRCLE_RADIUS) and direction for the next {@link #start}. */
    void setCircle(double x, double y, double z, double radius, boolean ccw) {
        cx = x;
        cy = y;
        cz = z;
        radiusM = radius > 0 ? radius : v.param(P_CIRCLE_RADIUS) / 100.0;
        double rate = Math.abs(v.param(P_CIRCLE_RATE));
        rateDegS = ccw ? -rate : rate;
    }

    double centerX() {
        return cx;
    }

    double centerY() {
        return cy;
    }

    double centerZ() {
        return cz;
    }

    double radius() {
        return radiusM;
    }

    /** Starts circling from the target's stopping point: the target rests there, angular speed 0. */
    void start() {
        Target t = v.target();
        t.resetToStoppingPoint(v.body(), v.param(Vehicle.P_PSC_POSXY_P), v.wpAccel(), v.wpSpeed(),
                v.param(Vehicle.P_PSC_POSZ_P), v.accelZ());
        v.body().initHorizontalController();
        limits();
        omega = 0;
        angleTotalRad = 0;
        if (radiusM <= 0) {
            angleRad = Math.toRadians(v.body().yawDeg);
        } else if (t.px == cx && t.py == cy) {
            angleRad = wrapPi(Math.toRadians(v.body().yawDeg) - Math.PI);
        } else {
            angleRad = Math.atan2(t.py - cy, t.px - cx);
        }
    }

    private void limits() {
        if (radiusM <= 0) {
            omegaMax = Math.toRadians(rateDegS);
            alpha = Math.max(Math.abs(omegaMax), ANGULAR_ACCEL_MIN_RADSS);
            return;
        }
        double vMax = Math.min(v.wpSpeed(), Math.sqrt(0.5 * v.wpAccel() * radiusM));
        double wMax = vMax / radiusM;
        omegaMax = Math.max(-wMax, Math.min(wMax, Math.toRadians(rateDegS)));
        alpha = Math.max(v.wpAccel() / radiusM, ANGULAR_ACCEL_MIN_RADSS);
    }

    /** One step: advance the point, shape the target after it, hold the altitude. */
    void update(double dt) {
        limits();
        if (omega < omegaMax) {
            omega = Math.min(omega + Math.abs(alpha) * dt, omegaMax);
        }
        if (omega > omegaMax) {
            omega = Math.max(omega - Math.abs(alpha) * dt, omegaMax);
        }
        double d = omega * dt;
        angleRad = wrapPi(angleRad + d);
        angleTotalRad += d;
        Target t = v.target();
        double px = cx;
        double py = cy;
        if (radiusM > 0) {
            px += radiusM * Math.cos(angleRad);
            py += radiusM * Math.sin(angleRad);
            yawDeg = Math.toDegrees(Math.atan2(cy - t.py, cx - t.px));
            if (((int) v.param(P_CIRCLE_OPTIONS) & FACE_DIRECTION_OF_TRAVEL) != 0) {
                yawDeg += rateDegS > 0 ? -90 : 90;
            }
            yawDeg = (yawDeg % 360 + 360) % 360;
        } else {
            yawDeg = (Math.toDegrees(angleRad) % 360 + 360) % 360;
        }
        t.shapeXYToPosVelAccel(px, py, 0, 0, 0, 0, v.wpSpeed(), v.wpAccel(), v.jerkXY(), dt);
        t.shapeZToVelocity(0, v.accelZ(), v.jerkZ(), dt);
    }

    /** Turns flown so far (absolute). */
    double turns() {
        return Math.abs(angleTotalRad) / (2 * Math.PI);
    }

    /** The heading the circle wants (deg). */
    double yawDeg() {
        return yawDeg;
    }

    /**
     * The point of the circle closest to the airframe's stopping point (ArduPilot measures the distance to the
     * centre in 3-D): writes {@code out[0..1]} and returns the 3-D distance from the stopping point to the centre.
     */
    double closestPoint(double[] out) {
        Target tmp = scratch;
        tmp.resetToStoppingPoint(v.body(), v.param(Vehicle.P_PSC_POSXY_P), v.wpAccel(), v.wpSpeed(),
                v.param(Vehicle.P_PSC_POSZ_P), v.accelZ());
        double ex = tmp.px - cx;
        double ey = tmp.py - cy;
        double ez = tmp.pz - cz;
        double dist = Math.sqrt(ex * ex + ey * ey + ez * ez);
        if (radiusM <= 0) {
            out[0] = cx;
            out[1] = cy;
        } else if (dist == 0) {
            double h = Math.toRadians(v.body().yawDeg);
            out[0] = cx - radiusM * Math.cos(h);
            out[1] = cy - radiusM * Math.sin(h);
        } else {
            out[0] = cx + ex / dist * radiusM;
            out[1] = cy + ey / dist * radiusM;
        }
        return dist;
    }

    private final Target scratch = new Target();

    private static double wrapPi(double a) {
        double r = (a + Math.PI) % (2 * Math.PI);
        if (r < 0) {
            r += 2 * Math.PI;
        }
        return r - Math.PI;
    }
}
