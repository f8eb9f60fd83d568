package org.ardusim.vehicle.dynamics;

import static org.ardusim.vehicle.dynamics.Shaping.clamp;

/**
 * The airframe: a 3-D point mass (x north, y east, z up, metres from home) moved by its thrust vector, gravity and
 * quadratic air drag against the wind, with the position controller that makes it follow a {@link Target}.
 *
 * <pre>
 *   horizontal: a_cmd = a_t + Kv·(v_t + Kp·(p_t − p) − v) + I,   I' = Ki·(velocity error)
 *               |a_cmd| ≤ g·tan(ANGLE_MAX);  lean acceleration a_lean follows a_cmd with τ = 0.12 s (attitude loop)
 *   vertical:   T_cmd = g + a_t,z + Kvz·(v_t,z + Kpz·(z_t − z) − v_z) + I_z,  0 ≤ T_cmd ≤ 2g, T follows with τ = 0.06 s
 *   forces:     a = a_lean + T·ẑ − g·ẑ − c_d·|v − w|·(v − w),   c_d = 0.012 1/m (≈ 22 m/s at full lean)
 *   ground:     z ≥ 0; on the ground with T ≤ g there is no motion (friction).
 * </pre>
 * Manual modes bypass the controller: lean acceleration from the sticks, thrust from the throttle.
 * Mutable, owned by one vehicle; the step allocates nothing.
 */
public final class Multicopter {
    public static final double G = 9.80665;
    public static final double DRAG_PER_M = 0.012;
    private static final double TAU_LEAN_S = 0.12;
    private static final double TAU_THRUST_S = 0.06;

    public double x, y, z;
    public double vx, vy, vz;
    /** Horizontal acceleration produced by the lean (m/s²) and vertical thrust acceleration (m/s²). */
    public double leanAx, leanAy, thrust;
    public double yawDeg;
    public double yawRateDegS;
    private double ix, iy, iz;
    private double lastAx, lastAy, lastAz;

    /** Horizontal control: track the target, or fly a given lean acceleration (ALT_HOLD / STABILIZE). */
    public boolean horizontalFromTarget = true;
    public double manualAx, manualAy;
    /** Vertical control: track the target, or a manual thrust as a fraction of the weight (STABILIZE). */
    public boolean verticalFromTarget = true;
    public double manualThrustOverWeight;

    public void step(Target t, Wind w, boolean motorsOn, double angleMaxRad, double kpXY, double kvXY, double kiXY,
                     double kpZ, double kvZ, double dt) {
        double aLimit = G * Math.tan(angleMaxRad);
        double cax;
        double cay;
        if (horizontalFromTarget) {
            double evx = t.vx + kpXY * (t.px - x) - vx;
            double evy = t.vy + kpXY * (t.py - y) - vy;
            ix = clamp(ix + kiXY * evx * dt, -aLimit / 2, aLimit / 2);
            iy = clamp(iy + kiXY * evy * dt, -aLimit / 2, aLimit / 2);
            cax = t.ax + kvXY * evx + ix;
            cay = t.ay + kvXY * evy + iy;
        } else {
            cax = manualAx;
            cay = manualAy;
        }
        double m = Math.hypot(cax, cay);
        if (m > aLimit) {
            cax *= aLimit / m;
            cay *= aLimit / m;
        }
        double thrustCmd;
        if (!motorsOn) {
            thrustCmd = 0;
            cax = cay = 0;
        } else if (verticalFromTarget) {
            double evz = t.vz + kpZ * (t.pz - z) - vz;
            iz = clamp(iz + 1.0 * evz * dt, -3, 3);
            thrustCmd = G + t.az + kvZ * evz + iz;
        } else {
            thrustCmd = manualThrustOverWeight * G;
        }
        thrustCmd = clamp(thrustCmd, 0, 2 * G);
        leanAx += (cax - leanAx) * Math.min(1, dt / TAU_LEAN_S);
        leanAy += (cay - leanAy) * Math.min(1, dt / TAU_LEAN_S);
        thrust += (thrustCmd - thrust) * Math.min(1, dt / TAU_THRUST_S);

        double rx = vx - w.wx;
        double ry = vy - w.wy;
        double rz = vz - w.wz;
        double rs = Math.sqrt(rx * rx + ry * ry + rz * rz);
        double ax = leanAx - DRAG_PER_M * rs * rx;
        double ay = leanAy - DRAG_PER_M * rs * ry;
        double az = thrust - G - DRAG_PER_M * rs * rz;
        boolean onGround = z <= 0 && az <= 0;
        if (onGround) {
            ax = ay = az = 0;
            vx = vy = vz = 0;
            z = 0;
            ix = iy = iz = 0;
        } else {
            vx += ax * dt;
            vy += ay * dt;
            vz += az * dt;
            x += vx * dt;
            y += vy * dt;
            z += vz * dt;
            if (z < 0) {
                z = 0;
                if (vz < 0) {
                    vz = 0;
                }
            }
        }
        lastAx = ax;
        lastAy = ay;
        lastAz = az;
    }

    /** Turns the heading toward {@code wantDeg} at most {@code rateDegS}. */
    public void yawToward(double wantDeg, double rateDegS, double dt) {
        double d = ((wantDeg - yawDeg) % 360 + 540) % 360 - 180;
        double step = rateDegS * dt;
        double before = yawDeg;
        yawDeg += clamp(d, -step, step);
        yawDeg = (yawDeg % 360 + 360) % 360;
        double dd = ((yawDeg - before) % 360 + 540) % 360 - 180;
        yawRateDegS = dt > 0 ? dd / dt : 0;
    }

    /** Roll angle (rad) implied by the lean acceleration in the body frame. */
    public double rollRad() {
        double h = Math.toRadians(yawDeg);
        double right = -leanAx * Math.sin(h) + leanAy * Math.cos(h);
        return Math.atan2(right, Math.max(1, thrust));
    }

    /** Pitch angle (rad), nose down positive acceleration forward gives negative pitch. */
    public double pitchRad() {
        double h = Math.toRadians(yawDeg);
        double fwd = leanAx * Math.cos(h) + leanAy * Math.sin(h);
        return -Math.atan2(fwd, Math.max(1, thrust));
    }

    public double thrustOverWeight() {
        return thrust / G;
    }

    public double groundSpeed() {
        return Math.hypot(vx, vy);
    }

    public double lastAz() {
        return lastAz;
    }

    public double lastAccelHorizontal() {
        return Math.hypot(lastAx, lastAy);
    }

    /** Puts the airframe at rest on the ground at the given local position (home). */
    public void placeOnGround(double px, double py, double headingDeg) {
        x = px;
        y = py;
        z = 0;
        vx = vy = vz = 0;
        leanAx = leanAy = thrust = 0;
        ix = iy = iz = 0;
        yawDeg = headingDeg;
    }
}
