package org.ardusim.vehicle.dynamics;

/**
 * Kinematic shaping helpers in the manner of ArduPilot's position controller: a square-root controller turns a
 * position error into the speed from which the target can still stop with a given deceleration (linear near zero),
 * and acceleration changes are jerk-limited. Pure functions; no state.
 */
public final class Shaping {
    private Shaping() {
    }

    /**
     * Speed toward a target {@code error} away: p·error near the target, sqrt(2·lim·(|error| − lim/(2p²))) beyond
     * lim/p², so that decelerating at {@code lim} stops exactly at the target.
     */
    public static double sqrtController(double error, double p, double lim) {
        if (lim <= 0) {
            return error * p;
        }
        if (p <= 0) {
            return Math.signum(error) * Math.sqrt(2 * lim * Math.abs(error));
        }
        double linear = lim / (p * p);
        double a = Math.abs(error);
        if (a <= linear) {
            return error * p;
        }
        return Math.signum(error) * Math.sqrt(2 * lim * (a - linear / 2));
    }

    /** Moves {@code a} toward {@code target} by at most jerk·dt. */
    public static double jerkLimit(double a, double target, double jerk, double dt) {
        double d = target - a;
        double m = jerk * dt;
        return d > m ? a + m : d < -m ? a - m : target;
    }

    public static double clamp(double v, double lo, double hi) {
        return v < lo ? lo : v > hi ? hi : v;
    }
}
