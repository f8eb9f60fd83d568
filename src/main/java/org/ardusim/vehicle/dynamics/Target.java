package org.ardusim.vehicle.dynamics;

import static org.ardusim.vehicle.dynamics.Shaping.clamp;
import static org.ardusim.vehicle.dynamics.Shaping.jerkLimit;
import static org.ardusim.vehicle.dynamics.Shaping.sqrtController;

/**
 * The kinematic target the position controller tracks: position, velocity and acceleration (x north, y east, z up,
 * metres from home). Flight modes move it with the shaping methods (toward a position, a velocity, or along an
 * S-curve leg); {@link Multicopter} then flies the airframe after it. Mutable, owned by one vehicle, no allocation.
 */
public final class Target {
    public double px, py, pz;
    public double vx, vy, vz;
    public double ax, ay, az;

    /** Snaps the target onto the airframe's state (mode entry), with zero acceleration. */
    public void resetTo(Multicopter m) {
        px = m.x;
        py = m.y;
        pz = m.z;
        vx = m.vx;
        vy = m.vy;
        vz = m.vz;
        ax = ay = az = 0;
    }

    public void resetXYTo(Multicopter m) {
        px = m.x;
        py = m.y;
        vx = m.vx;
        vy = m.vy;
        ax = ay = 0;
    }

    public void resetZTo(Multicopter m) {
        pz = m.z;
        vz = m.vz;
        az = 0;
    }

    /**
     * Shapes the horizontal target toward a fixed position: velocity from a square-root controller (stopping at half
     * the acceleration limit, as observed on ArduCopter 4.7), velocity loop gain jerk/accel, jerk-limited acceleration.
     */
    public void shapeXYToPosition(double destX, double destY, double speed, double accel, double jerk, double dt) {
        double ex = destX - px;
        double ey = destY - py;
        double d = Math.hypot(ex, ey);
        double kv = jerk / accel;
        double cx = 0;
        double cy = 0;
        if (d > 1e-9) {
            double vc = Math.min(speed, sqrtController(d, kv, accel * 0.5));
            cx = ex / d * vc;
            cy = ey / d * vc;
        }
        shapeXYToVelocityInternal(cx, cy, kv, accel, jerk, dt);
        integrateXY(dt);
    }

    /** Shapes the horizontal target toward a velocity (GUIDED velocity, LOITER sticks, BRAKE). */
    public void shapeXYToVelocity(double wantVx, double wantVy, double accel, double jerk, double dt) {
        shapeXYToVelocityInternal(wantVx, wantVy, jerk / accel, accel, jerk, dt);
        integrateXY(dt);
    }

    private void shapeXYToVelocityInternal(double wvx, double wvy, double kv, double accel, double jerk, double dt) {
        double dax = (wvx - vx) * kv;
        double day = (wvy - vy) * kv;
        double m = Math.hypot(dax, day);
        if (m > accel) {
            dax *= accel / m;
            day *= accel / m;
        }
        double jx = dax - ax;
        double jy = day - ay;
        double jm = Math.hypot(jx, jy);
        double lim = jerk * dt;
        if (jm > lim) {
            jx *= lim / jm;
            jy *= lim / jm;
        }
        ax += jx;
        ay += jy;
    }

    private void integrateXY(double dt) {
        px += vx * dt + ax * dt * dt / 2;
        py += vy * dt + ay * dt * dt / 2;
        vx += ax * dt;
        vy += ay * dt;
    }

    /** Shapes the vertical target toward an altitude, climbing at most {@code up}, descending at most {@code down}. */
    public void shapeZToAltitude(double destZ, double up, double down, double accel, double jerk, double dt) {
        double kv = jerk / accel;
        double vc = clamp(sqrtController(destZ - pz, kv, accel * 0.5), -down, up);
        shapeZToVelocity(vc, accel, jerk, dt);
    }

    /** Shapes the vertical target toward a climb rate (m/s, up positive). */
    public void shapeZToVelocity(double wantVz, double accel, double jerk, double dt) {
        double kv = jerk / accel;
        double da = clamp((wantVz - vz) * kv, -accel, accel);
        az = jerkLimit(az, da, jerk, dt);
        pz += vz * dt + az * dt * dt / 2;
        vz += az * dt;
    }

    /** Sets the target to a point on a leg (AUTO): origin + direction · s, with speed v and acceleration a along it. */
    public void setOnLeg(double ox, double oy, double oz, double ux, double uy, double uz, double s, double v, double a) {
        px = ox + ux * s;
        py = oy + uy * s;
        pz = oz + uz * s;
        vx = ux * v;
        vy = uy * v;
        vz = uz * v;
        ax = ux * a;
        ay = uy * a;
        az = uz * a;
    }

    /** Adds a second leg's contribution (corner blending: the next leg starts while the previous one decelerates). */
    public void addLeg(double ux, double uy, double uz, double s, double v, double a) {
        px += ux * s;
        py += uy * s;
        pz += uz * s;
        vx += ux * v;
        vy += uy * v;
        vz += uz * v;
        ax += ux * a;
        ay += uy * a;
        az += uz * a;
    }
}
