package org.ardusim.vehicle.dynamics;

/**
 * A rest-to-rest, jerk-limited (7-segment) 1-D profile over a distance: jerk ±J, acceleration up to A, speed up to
 * V; the acceleration and deceleration phases are mirror images. This is how the embedded vehicle flies a waypoint
 * leg, like ArduCopter's S-curves (which use a smoother, snap-limited jerk). Evaluated at any time in O(1); mutable
 * so that a vehicle reuses one instance per leg slot without allocating.
 */
public final class SCurve {
    private double jerk;
    private double tj;
    private double ta;
    private double tacc;
    private double tcruise;
    private double vpeak;
    private double length;
    private double total;
    // outputs of the last evaluate()
    private double s;
    private double v;
    private double a;

    /** Plans the profile; degenerate inputs give a zero-length, zero-duration profile. */
    public void plan(double lengthM, double speedMax, double accelMax, double jerkMax) {
        length = Math.max(0, lengthM);
        jerk = Math.max(1e-3, jerkMax);
        double amax = Math.max(1e-3, accelMax);
        double vmax = Math.max(1e-3, speedMax);
        if (length < 1e-6) {
            tj = ta = tacc = tcruise = vpeak = total = 0;
            return;
        }
        if (2 * accelDistance(vmax, amax) <= length) {
            vpeak = vmax;
        } else {
            double lo = 0;
            double hi = vmax;
            for (int i = 0; i < 50; i++) {
                double mid = (lo + hi) / 2;
                if (2 * accelDistance(mid, amax) > length) {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            vpeak = lo;
        }
        phases(vpeak, amax);
        tcruise = Math.max(0, (length - 2 * vpeak * tacc / 2) / vpeak);
        total = 2 * tacc + tcruise;
    }

    private void phases(double vp, double amax) {
        if (vp >= amax * amax / jerk) {
            tj = amax / jerk;
            ta = (vp - amax * amax / jerk) / amax;
        } else {
            tj = Math.sqrt(vp / jerk);
            ta = 0;
        }
        tacc = 2 * tj + ta;
    }

    private double accelDistance(double vp, double amax) {
        phases(vp, amax);
        return vp * tacc / 2;
    }

    public double duration() {
        return total;
    }

    public double length() {
        return length;
    }

    /** Duration of the acceleration phase (equal to the deceleration phase), s. */
    public double accelTime() {
        return total <= 0 ? 0 : tacc;
    }

    public double peakSpeed() {
        return vpeak;
    }

    /** Evaluates at time t (clamped to [0, duration]); read the result with s(), v(), a(). */
    public void evaluate(double t) {
        if (total <= 0) {
            s = length;
            v = 0;
            a = 0;
            return;
        }
        if (t <= 0) {
            s = v = a = 0;
        } else if (t >= total) {
            s = length;
            v = a = 0;
        } else if (t < tacc) {
            accelPhase(t);
        } else if (t <= tacc + tcruise) {
            s = vpeak * tacc / 2 + vpeak * (t - tacc);
            v = vpeak;
            a = 0;
        } else {
            accelPhase(total - t);
            s = length - s;
            a = -a;
        }
    }

    private void accelPhase(double t) {
        double j = jerk;
        if (t <= tj) {
            a = j * t;
            v = j * t * t / 2;
            s = j * t * t * t / 6;
            return;
        }
        double a1 = j * tj;
        double v1 = j * tj * tj / 2;
        double s1 = j * tj * tj * tj / 6;
        if (t <= tj + ta) {
            double u = t - tj;
            a = a1;
            v = v1 + a1 * u;
            s = s1 + v1 * u + a1 * u * u / 2;
            return;
        }
        double v2 = v1 + a1 * ta;
        double s2 = s1 + v1 * ta + a1 * ta * ta / 2;
        double u = t - tj - ta;
        a = a1 - j * u;
        v = v2 + a1 * u - j * u * u / 2;
        s = s2 + v2 * u + a1 * u * u / 2 - j * u * u * u / 6;
    }

    public double s() {
        return s;
    }

    public double v() {
        return v;
    }

    public double a() {
        return a;
    }
}
