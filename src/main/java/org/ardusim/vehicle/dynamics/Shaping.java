package org.ardusim.vehicle.dynamics;

/**
 * Kinematic shaping rules of ArduPilot's position controller (AP_Math control), as pure functions on one axis:
 * a square-root controller turns an error into a correction that can still stop within a given limit; a velocity is
 * reached with jerk-limited acceleration; a position is reached by shaping a velocity toward it. The two-axis forms
 * live in {@link Target}. No state.
 */
public final class Shaping {
    /** ArduPilot's float comparisons use FLT_EPSILON. */
    static final double EPS = 1.1920929e-7;

    private Shaping() {
    }

    /**
     * Correction for an {@code error}: p·error near zero, sqrt(2·lim·(|error| − lim/(2p²))) beyond lim/p², so that
     * decelerating at {@code lim} ends exactly at zero error; p = 0 gives the pure square root, lim ≤ 0 the linear
     * law. With dt > 0 the correction never overshoots the error within one step.
     */
    public static double sqrtController(double error, double p, double lim, double dt) {
        double c;
        if (lim <= EPS) {
            c = error * p;
        } else if (Math.abs(p) < EPS) {
            c = Math.signum(error) * Math.sqrt(2 * lim * Math.abs(error));
        } else {
            double linear = lim / (p * p);
            if (error > linear) {
                c = Math.sqrt(2 * lim * (error - linear / 2));
            } else if (error < -linear) {
                c = -Math.sqrt(2 * lim * (-error - linear / 2));
            } else {
                c = error * p;
            }
        }
        if (dt > 0) {
            double m = Math.abs(error) / dt;
            return clamp(c, -m, m);
        }
        return c;
    }

    /** {@link #sqrtController(double, double, double, double)} without the one-step limit. */
    public static double sqrtController(double error, double p, double lim) {
        return sqrtController(error, p, lim, 0);
    }

    /** Distance needed to stop from {@code speed} under the square-root controller (p, accel): its inverse. */
    public static double stoppingDistance(double speed, double p, double accel) {
        if (accel > EPS && Math.abs(p) < EPS) {
            return speed * speed / (2 * accel);
        }
        if (accel <= EPS && Math.abs(p) >= EPS) {
            return speed / p;
        }
        if (accel <= EPS) {
            return 0;
        }
        if (Math.abs(speed) < accel / p) {
            return speed / p;
        }
        double d = accel / (2 * p * p) + speed * speed / (2 * accel);
        return speed > 0 ? d : -d;
    }

    /**
     * The largest magnitude along direction (dx, dy, dz) that keeps its horizontal part within {@code maxXY}, its
     * climb within {@code maxUp} and its descent within {@code maxDown}; 0 for a zero direction or a zero limit.
     */
    public static double kinematicLimit(double dx, double dy, double dz, double maxXY, double maxUp, double maxDown) {
        double lenSq = dx * dx + dy * dy + dz * dz;
        if (lenSq < EPS || Math.abs(maxXY) < EPS || Math.abs(maxUp) < EPS || Math.abs(maxDown) < EPS) {
            return 0;
        }
        maxXY = Math.abs(maxXY);
        maxUp = Math.abs(maxUp);
        maxDown = Math.abs(maxDown);
        double len = Math.sqrt(lenSq);
        double z = dz / len;
        double xy = norm(dx, dy) / len;
        if (xy < EPS) {
            return z > 0 ? maxUp : maxDown;
        }
        if (Math.abs(z) < EPS) {
            return maxXY;
        }
        double slope = z / xy;
        if (slope > 0) {
            return Math.abs(slope) < maxUp / maxXY ? maxXY / xy : Math.abs(maxUp / z);
        }
        return Math.abs(slope) < maxDown / maxXY ? maxXY / xy : Math.abs(maxDown / z);
    }

    /** Acceleration moved toward {@code want} by at most jerk·dt. */
    public static double shapeAccel(double want, double accel, double jerk, double dt) {
        if (dt <= 0) {
            return accel;
        }
        return accel + clamp(want - accel, -jerk * dt, jerk * dt);
    }

    /**
     * New acceleration that takes {@code vel} toward {@code velIn} (with feed-forward {@code accelIn}): a
     * square-root law on the velocity error (gain jerk/accel, limit jerk), clamped to [accelMin, accelMax], then
     * jerk-limited.
     */
    public static double shapeVelAccel(double velIn, double accelIn, double vel, double accel, double accelMin,
                                       double accelMax, double jerk, double dt, boolean limitTotal) {
        double err = velIn - vel;
        double kpa = err > 0 ? jerk / accelMax : jerk / -accelMin;
        double a = clamp(sqrtController(err, kpa, jerk, dt), accelMin, accelMax) + accelIn;
        if (limitTotal) {
            a = clamp(a, accelMin, accelMax);
        }
        return shapeAccel(a, accel, jerk, dt);
    }

    /**
     * New acceleration that takes {@code pos} toward {@code posIn}: a velocity from a square-root law on the
     * position error (gain jerk/(2·accel), limit accel/2, clamped to [velMin, velMax] when either is set) plus
     * {@code velIn}, then {@link #shapeVelAccel}.
     */
    public static double shapePosVelAccel(double posIn, double velIn, double accelIn, double pos, double vel,
                                          double accel, double velMin, double velMax, double accelMin,
                                          double accelMax, double jerk, double dt, boolean limitTotal) {
        double err = posIn - pos;
        double tcMax;
        double kpv;
        if (err > 0) {
            tcMax = -0.5 * accelMin;
            kpv = 0.5 * jerk / -accelMin;
        } else {
            tcMax = 0.5 * accelMax;
            kpv = 0.5 * jerk / accelMax;
        }
        double v = sqrtController(err, kpv, tcMax, dt);
        if (velMin < -EPS || velMax > EPS) {
            v = clamp(v, velMin, velMax);
        }
        v += velIn;
        if (limitTotal && velMax > velMin) {
            v = clamp(v, velMin, velMax);
        }
        return shapeVelAccel(v, accelIn, vel, accel, accelMin, accelMax, jerk, dt, limitTotal);
    }

    /** sqrt(x² + y²) without Math.hypot's overflow care (and cost): the dynamics never come near overflow. */
    public static double norm(double x, double y) {
        return Math.sqrt(x * x + y * y);
    }

    public static double clamp(double v, double lo, double hi) {
        return v < lo ? lo : v > hi ? hi : v;
    }
}
