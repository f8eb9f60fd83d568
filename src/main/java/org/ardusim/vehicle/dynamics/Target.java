package org.ardusim.vehicle.dynamics;

import static org.ardusim.vehicle.dynamics.Shaping.EPS;
import static org.ardusim.vehicle.dynamics.Shaping.clamp;
import static org.ardusim.vehicle.dynamics.Shaping.shapePosVelAccel;
import static org.ardusim.vehicle.dynamics.Shaping.shapeVelAccel;
import static org.ardusim.vehicle.dynamics.Shaping.sqrtController;

/**
 * The kinematic target the position controller tracks (ArduPilot's "desired" position, velocity and acceleration;
 * x north, y east, z up, metres from home). Flight modes move it with the shaping methods, which follow
 * AC_PosControl's input_* rules: first the target advances with its current velocity and acceleration, then the new
 * acceleration is shaped toward the wanted position or velocity. Waypoint navigation sets it directly along its
 * S-curves. {@link Multicopter} flies the airframe after it. Mutable, owned by one vehicle, no allocation.
 */
public final class Target {
    /** Overspeed gain of ArduPilot's vertical controller: extra acceleration when above the climb/descent limit. */
    private static final double OVERSPEED_GAIN_Z = 2.0;
    /** Largest downward acceleration the vertical shaping asks for (m/s²), as ArduPilot. */
    private static final double ACCEL_DOWN_CAP = 7.5;
    /** Cross-track share of the acceleration limit while a velocity is being reached (zero-overshoot corners). */
    private static final double CORNER_ACCEL_RATIO = 1 / Math.sqrt(2);

    public double px, py, pz;
    public double vx, vy, vz;
    public double ax, ay, az;
    // results of sqrtOf / limit
    private double lx, ly;

    /** Snaps the target onto the airframe's state (mode entry), with zero acceleration. */
    public void resetTo(Multicopter m) {
        resetXYTo(m);
        resetZTo(m);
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
     * Target at rest at the airframe's stopping point (ArduPilot's init_*_controller_stopping_point): horizontally
     * the point it would stop at under the square-root controller (gain {@code pXY}, deceleration {@code accelXY},
     * speed at most {@code speedXY}), vertically likewise with ({@code pZ}, {@code accelZ}).
     */
    public void resetToStoppingPoint(Multicopter m, double pXY, double accelXY, double speedXY, double pZ,
                                     double accelZ) {
        px = m.x;
        py = m.y;
        double sp = Shaping.norm(m.vx, m.vy);
        if (sp > EPS) {
            double d = Shaping.stoppingDistance(Math.min(sp, speedXY), pXY, accelXY);
            if (d > EPS) {
                px += m.vx * d / sp;
                py += m.vy * d / sp;
            }
        }
        pz = m.z;
        if (pZ > EPS && accelZ > EPS) {
            pz += clamp(Shaping.stoppingDistance(m.vz, pZ, accelZ), -2.0, 3.0);
        }
        vx = vy = vz = 0;
        ax = ay = az = 0;
    }

    /** Sets position, velocity and acceleration (waypoint navigation). */
    public void set(double x, double y, double z, double vxIn, double vyIn, double vzIn, double axIn, double ayIn,
                    double azIn) {
        px = x;
        py = y;
        pz = z;
        vx = vxIn;
        vy = vyIn;
        vz = vzIn;
        ax = axIn;
        ay = ayIn;
        az = azIn;
    }

    // ---------------------------------------------------------------- horizontal

    /**
     * Shapes the horizontal target toward a fixed position (GUIDED goto, hold): the target first advances, then the
     * wanted velocity is sqrt_controller(distance, jerk/(2·accel), accel/2) capped at {@code speed}, and the
     * acceleration is shaped toward it ({@link #shapeXYToVelocity}'s rule).
     */
    public void shapeXYToPosition(double destX, double destY, double speed, double accel, double jerk, double dt) {
        integrateXY(dt);
        shapePosXY(destX, destY, 0, 0, 0, 0, speed, accel, jerk, dt, false);
    }

    /**
     * Shapes the horizontal target toward a moving point with its own velocity and acceleration (circling): as
     * {@link #shapeXYToPosition} with the point's velocity and acceleration fed forward.
     */
    public void shapeXYToPosVelAccel(double posX, double posY, double velX, double velY, double accX, double accY,
                                     double speed, double accel, double jerk, double dt) {
        integrateXY(dt);
        shapePosXY(posX, posY, velX, velY, accX, accY, speed, accel, jerk, dt, false);
    }

    /**
     * Shapes the horizontal target toward a velocity (GUIDED velocity, LOITER sticks, braking): the target first
     * advances, then the acceleration follows sqrt_controller(velocity error, jerk/accel, jerk), at most
     * {@code accel} (across the wanted direction at most accel/√2 while there is an along-track part), jerk-limited.
     */
    public void shapeXYToVelocity(double wantVx, double wantVy, double accel, double jerk, double dt) {
        integrateXY(dt);
        shapeVelXY(wantVx, wantVy, 0, 0, accel, jerk, dt, true);
    }

    private void shapePosXY(double posX, double posY, double velX, double velY, double accX, double accY,
                            double speed, double accel, double jerk, double dt, boolean limitTotal) {
        sqrtOf(posX - px, posY - py, 0.5 * jerk / accel, 0.5 * accel, dt);
        if (speed > EPS) {
            limit(lx, ly, speed);
        }
        double wx = lx + velX;
        double wy = ly + velY;
        if (limitTotal && speed > EPS) {
            limit(wx, wy, speed);
            wx = lx;
            wy = ly;
        }
        shapeVelXY(wx, wy, accX, accY, accel, jerk, dt, limitTotal);
    }

    private void shapeVelXY(double wvx, double wvy, double accX, double accY, double accel, double jerk, double dt,
                            boolean limitTotal) {
        sqrtOf(wvx - vx, wvy - vy, jerk / accel, jerk, dt);
        double tx = lx;
        double ty = ly;
        double wm = Shaping.norm(wvx, wvy);
        if (wm < EPS) {
            limit(tx, ty, accel);
            tx = lx;
            ty = ly;
        } else {
            double ux = wvx / wm;
            double uy = wvy / wm;
            double along = ux * tx + uy * ty;
            double cx = tx - ux * along;
            double cy = ty - uy * along;
            double cross = Shaping.norm(cx, cy);
            if (along * along <= cross * cross) {
                limit(tx, ty, accel);
                tx = lx;
                ty = ly;
            } else {
                double cmax = CORNER_ACCEL_RATIO * accel;
                if (cross > cmax) {
                    cx *= cmax / cross;
                    cy *= cmax / cross;
                    cross = cmax;
                }
                double alongMax = Math.sqrt(Math.max(0, accel * accel - cross * cross));
                along = clamp(along, -alongMax, alongMax);
                tx = cx + ux * along;
                ty = cy + uy * along;
            }
        }
        tx += accX;
        ty += accY;
        if (limitTotal) {
            limit(tx, ty, accel);
            tx = lx;
            ty = ly;
        }
        // jerk limit on the change of acceleration
        limit(tx - ax, ty - ay, jerk * dt);
        ax += lx;
        ay += ly;
    }

    /** The error vector scaled to length sqrtController(|error|, p, lim, dt), into (lx, ly). */
    private void sqrtOf(double ex, double ey, double p, double lim, double dt) {
        double e = Shaping.norm(ex, ey);
        if (e > EPS) {
            double c = sqrtController(e, p, lim, dt) / e;
            lx = ex * c;
            ly = ey * c;
        } else {
            lx = ly = 0;
        }
    }

    /** (x, y) shortened to at most {@code max}, into (lx, ly). */
    private void limit(double x, double y, double max) {
        double m = Shaping.norm(x, y);
        if (m > max && m > 0) {
            x *= max / m;
            y *= max / m;
        }
        lx = x;
        ly = y;
    }

    private void integrateXY(double dt) {
        px += vx * dt + ax * 0.5 * dt * dt;
        py += vy * dt + ay * 0.5 * dt * dt;
        vx += ax * dt;
        vy += ay * dt;
    }

    // ---------------------------------------------------------------- vertical

    /**
     * Shapes the vertical target toward an altitude (take-off, hold), climbing at most {@code up} and descending at
     * most {@code down} (ArduPilot's input_pos_vel_accel_U: shape_pos_vel_accel with accelerations in
     * [−min(accel, 7.5), accel], raised while beyond a speed limit).
     */
    public void shapeZToAltitude(double destZ, double up, double down, double accel, double jerk, double dt) {
        double gain = overspeedGain(up, down);
        integrateZ(dt);
        double a = accel * gain;
        az = shapePosVelAccel(destZ, 0, 0, pz, vz, az, -Math.abs(down), up, -clamp(a, 0, ACCEL_DOWN_CAP), a,
                jerk * gain, dt, false);
    }

    /** Shapes the vertical target toward a climb rate (m/s, up positive), as ArduPilot's input_vel_accel_U. */
    public void shapeZToVelocity(double wantVz, double accel, double jerk, double dt) {
        integrateZ(dt);
        az = shapeVelAccel(wantVz, 0, vz, az, -clamp(accel, 0, ACCEL_DOWN_CAP), accel, jerk, dt, false);
    }

    /** Keeps the altitude target moving at a climb rate with the given limits (circling at constant height). */
    public void holdZ(double accel, double jerk, double dt) {
        shapeZToVelocity(0, accel, jerk, dt);
    }

    private double overspeedGain(double up, double down) {
        if (down > EPS && vz < -Math.abs(down)) {
            return OVERSPEED_GAIN_Z * vz / -Math.abs(down);
        }
        if (up > EPS && vz > up) {
            return OVERSPEED_GAIN_Z * vz / up;
        }
        return 1;
    }

    private void integrateZ(double dt) {
        pz += vz * dt + az * 0.5 * dt * dt;
        vz += az * dt;
    }
}
