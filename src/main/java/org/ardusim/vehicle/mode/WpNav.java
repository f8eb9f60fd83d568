package org.ardusim.vehicle.mode;

import org.ardusim.vehicle.Vehicle;
import org.ardusim.vehicle.dynamics.SCurve;
import org.ardusim.vehicle.dynamics.Target;

/**
 * Waypoint navigation, as ArduCopter's AC_WPNav: a straight 3-D leg flown with a jerk-limited S-curve (speed
 * WPNAV_SPEED or a DO_CHANGE_SPEED value, WPNAV_SPEED_UP/DN vertically, acceleration WPNAV_ACCEL / WPNAV_ACCEL_Z,
 * jerk WPNAV_JERK / PSC_JERK_Z). When a leg is followed by another without a stop, the next leg starts as soon as
 * the target is within the waypoint radius of the corner and both profiles are added while the first one finishes
 * decelerating: the corner is rounded and flown at a reduced speed. A leg begun while the target is still moving
 * first brakes to a stop. Speed changes during a leg rescale the leg's time.
 */
public final class WpNav {
    private final Vehicle v;
    private final SCurve cur = new SCurve();
    private final SCurve prev = new SCurve();
    private double ox, oy, oz, ux, uy, uz, dx, dy, dz;
    private double t;
    private boolean active;
    private double pux, puy, puz, pt;
    private boolean prevActive;
    private double plannedSpeed;
    private double timeScale = 1;
    private boolean braking;

    WpNav(Vehicle v) {
        this.v = v;
    }

    /** Starts a leg from where the target stops (braking first if it is moving). */
    public void startFromStop(double destX, double destY, double destZ) {
        prevActive = false;
        Target tg = v.target();
        double sp = Math.sqrt(tg.vx * tg.vx + tg.vy * tg.vy + tg.vz * tg.vz);
        dx = destX;
        dy = destY;
        dz = destZ;
        active = true;
        if (sp > 0.2) {
            braking = true;
            return;
        }
        braking = false;
        plan(tg.px, tg.py, tg.pz);
    }

    /** Starts the next leg from the current leg's destination, blending with the current leg's remainder. */
    public void startNext(double destX, double destY, double destZ) {
        if (!active || braking) {
            startFromStop(destX, destY, destZ);
            return;
        }
        copyCurve();
        pux = ux;
        puy = uy;
        puz = uz;
        pt = t;
        prevActive = t < cur.duration();
        double sx = dx;
        double sy = dy;
        double sz = dz;
        dx = destX;
        dy = destY;
        dz = destZ;
        plan(sx, sy, sz);
    }

    private void copyCurve() {
        // re-plan prev identically to cur (same inputs), cheaper than keeping the inputs around twice
        prev.plan(cur.length(), lastV, lastA, lastJ);
    }

    private double lastV, lastA, lastJ;

    private void plan(double fromX, double fromY, double fromZ) {
        ox = fromX;
        oy = fromY;
        oz = fromZ;
        double ex = dx - ox;
        double ey = dy - oy;
        double ez = dz - oz;
        double len = Math.sqrt(ex * ex + ey * ey + ez * ez);
        if (len > 1e-6) {
            ux = ex / len;
            uy = ey / len;
            uz = ez / len;
        } else {
            ux = uy = uz = 0;
        }
        double h = Math.hypot(ux, uy);
        double az = Math.abs(uz);
        double vxy = v.wpSpeed();
        plannedSpeed = vxy;
        timeScale = 1;
        double vmax = Double.MAX_VALUE;
        double amax = Double.MAX_VALUE;
        double jmax = Double.MAX_VALUE;
        if (h > 1e-6) {
            vmax = vxy / h;
            amax = v.wpAccel() / h;
            jmax = v.wpJerk() / h;
        }
        if (az > 1e-6) {
            vmax = Math.min(vmax, (uz > 0 ? v.climbSpeed() : v.descentSpeed()) / az);
            amax = Math.min(amax, v.accelZ() / az);
            jmax = Math.min(jmax, v.jerkZ() / az);
        }
        if (len <= 1e-6) {
            vmax = amax = jmax = 1;
        }
        lastV = vmax;
        lastA = amax;
        lastJ = jmax;
        cur.plan(len, vmax, amax, jmax);
        t = 0;
    }

    /** Advances the leg(s) by dt and writes the target. */
    public void update(double dt) {
        Target tg = v.target();
        if (!active) {
            return;
        }
        if (braking) {
            tg.shapeXYToVelocity(0, 0, v.wpAccel(), v.jerkXY(), dt);
            tg.shapeZToVelocity(0, v.accelZ(), v.jerkZ(), dt);
            if (Math.hypot(tg.vx, tg.vy) < 0.05 && Math.abs(tg.vz) < 0.05) {
                braking = false;
                tg.vx = tg.vy = tg.vz = 0;
                tg.ax = tg.ay = tg.az = 0;
                plan(tg.px, tg.py, tg.pz);
            }
            return;
        }
        double want = plannedSpeed > 0 ? v.wpSpeed() / plannedSpeed : 1;
        want = Math.max(0.05, Math.min(2, want));
        double step = 0.5 * dt;
        timeScale += Math.max(-step, Math.min(step, want - timeScale));
        double sdt = dt * timeScale;
        t += sdt;
        cur.evaluate(t);
        double k = timeScale;
        tg.setOnLeg(ox, oy, oz, ux, uy, uz, cur.s(), cur.v() * k, cur.a() * k * k);
        if (prevActive) {
            pt += sdt;
            prev.evaluate(pt);
            tg.addLeg(pux, puy, puz, prev.s() - prev.length(), prev.v() * k, prev.a() * k * k);
            if (pt >= prev.duration()) {
                prevActive = false;
            }
        }
    }

    /** Distance still to go along the current leg (metres). */
    public double remaining() {
        return braking ? Double.MAX_VALUE : cur.length() - cur.s();
    }

    /** Simulated time left on the current leg's profile (s), at the current speed scaling. */
    public double timeRemaining() {
        return braking ? Double.MAX_VALUE : Math.max(0, cur.duration() - t) / Math.max(0.05, timeScale);
    }

    /** The current leg's acceleration-phase duration (s). */
    public double accelTime() {
        return cur.accelTime();
    }

    /** The current leg's profile has ended (the target rests at the destination). */
    public boolean finished() {
        return active && !braking && t >= cur.duration() && !prevActive;
    }

    public boolean active() {
        return active;
    }

    public void stop() {
        active = false;
        prevActive = false;
        braking = false;
    }

    public double destX() {
        return dx;
    }

    public double destY() {
        return dy;
    }

    public double destZ() {
        return dz;
    }

    /** Heading (deg) from the leg's origin to its destination, NaN for a (nearly) vertical leg. */
    public double legBearingDeg() {
        if (Math.hypot(ux, uy) < 0.1) {
            return Double.NaN;
        }
        return (Math.toDegrees(Math.atan2(uy, ux)) + 360) % 360;
    }
}
