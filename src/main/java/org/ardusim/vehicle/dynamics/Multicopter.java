package org.ardusim.vehicle.dynamics;

import static org.ardusim.vehicle.dynamics.Shaping.clamp;

/**
 * The airframe: a 3-D point mass (x north, y east, z up, metres from home) moved by its thrust vector, gravity and
 * SITL's frame drag against the wind, with ArduCopter's position controller that makes it follow a {@link Target}.
 *
 * <pre>
 *   horizontal: v_t' = v_t + sqrt_controller(p_t − p, PSC_POSXY_P, 2.5 m/s²)
 *               e    = low-pass(v_t' − v, 5 Hz);  a_cmd = a_t + PSC_VELXY_P·e + I + 0.25·low-pass(ė, 5 Hz)
 *               I'   = PSC_VELXY_I·e, |I| ≤ 10 m/s², frozen while a_cmd is lean-limited in its direction
 *               |a_cmd| ≤ g·tan(ANGLE_MAX), the along-track part given up first;  a_lean → a_cmd with τ = 0.12 s
 *   vertical:   T_cmd = g + a_t,z + Kvz·(v_t,z + Kpz·(z_t − z) − v_z) + I_z,  0 ≤ T_cmd ≤ 2g, T follows with τ = 0.06 s
 *   drag:       per axis of the thrust frame (along it, across it): Kq·|u|·u + Km·sqrt(|T|)·u for air velocity u
 *               (SITL's default frame: 3 kg, quadratic areaCd and rotor momentum drag, lean-saturated at 9.9 m/s)
 *   forces:     a = a_lean + T·ẑ − g·ẑ − drag
 *   ground:     z ≥ 0; on the ground with T ≤ g there is no motion (friction).
 * </pre>
 * Manual modes bypass the controller: lean acceleration from the sticks, thrust from the throttle.
 * Mutable, owned by one vehicle; the step allocates nothing.
 */
public final class Multicopter {
    public static final double G = 9.80665;
    /**
     * Quadratic drag per axis (1/m): SITL's frame areaCd·ρ/(2·mass) = 0.1743·1.222/(2·3) = 0.0355, times
     * {@link #DRAG_CALIBRATION}.
     */
    public static final double QUAD_DRAG_PER_M = 0.0355 * 1.047;
    /**
     * Rotor momentum drag per sqrt(thrust acceleration) (1/s per sqrt(m/s²)): SITL's 4 rotors each
     * 0.2·sqrt(ρ·A/4)·sqrt(thrust/4), over the 3 kg mass = 0.0793 (about 0.25 1/s in hover), times
     * {@link #DRAG_CALIBRATION}.
     */
    public static final double MOMENTUM_DRAG = 0.0793 * 1.047;
    /**
     * Scale on SITL's nominal drag so that, as measured on ArduCopter SITL 4.7, the vehicle saturates its 30° lean
     * at 9.93 m/s (WPNAV_SPEED 10 m/s is not quite reached): 5.62 m/s² of drag there.
     */
    public static final double DRAG_CALIBRATION = 1.047;
    private static final double TAU_LEAN_S = 0.12;
    /** Acceleration limit of the position correction (m/s²): ArduPilot's correction limit, WPNAV_ACCEL's default. */
    private static final double CORRECTION_ACCEL = 2.5;
    /** PSC_VELXY_FLTE: low-pass on the velocity error (Hz). */
    private static final double VEL_ERROR_FILTER_HZ = 5;
    /** PSC_VELXY_FLTD: low-pass on its derivative (Hz). */
    private static final double VEL_DERIVATIVE_FILTER_HZ = 5;
    /** PSC_VELXY_D (s). */
    private static final double VEL_D = 0.25;
    /** PSC_VELXY_IMAX: 1000 cm/s² (m/s²). */
    private static final double VEL_I_MAX = 10;
    private static final double TAU_THRUST_S = 0.06;

    public double x, y, z;
    public double vx, vy, vz;
    /** Horizontal acceleration produced by the lean (m/s²) and vertical thrust acceleration (m/s²). */
    public double leanAx, leanAy, thrust;
    public double yawDeg;
    public double yawRateDegS;
    private double ix, iy, iz;
    private double lastAx, lastAy, lastAz;
    private double dragX, dragY, dragZ;
    private double errX, errY, derX, derY;
    private double limitX, limitY;
    private boolean resetPid = true;
    private double cmdX, cmdY;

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
            // position P (square-root beyond the correction acceleration) feeding the velocity target
            double ex = t.px - x;
            double ey = t.py - y;
            double e = Shaping.norm(ex, ey);
            double vtx = t.vx;
            double vty = t.vy;
            if (e > 1e-9) {
                double c = Shaping.sqrtController(e, kpXY, CORRECTION_ACCEL, 0) / e;
                vtx += ex * c;
                vty += ey * c;
            }
            // velocity PID on a filtered error, with derivative and an anti-windup integrator (AC_PID_2D)
            double rawX = vtx - vx;
            double rawY = vty - vy;
            if (resetPid) {
                resetPid = false;
                errX = rawX;
                errY = rawY;
                derX = derY = 0;
            } else {
                double lastX = errX;
                double lastY = errY;
                double aE = dt / (dt + 1 / (2 * Math.PI * VEL_ERROR_FILTER_HZ));
                errX += (rawX - errX) * aE;
                errY += (rawY - errY) * aE;
                double aD = dt / (dt + 1 / (2 * Math.PI * VEL_DERIVATIVE_FILTER_HZ));
                derX += ((errX - lastX) / dt - derX) * aD;
                derY += ((errY - lastY) / dt - derY) * aD;
            }
            double dix = kiXY * errX * dt;
            double diy = kiXY * errY * dt;
            double before = Shaping.norm(ix, iy);
            ix += dix;
            iy += diy;
            double after = Shaping.norm(ix, iy);
            if (dix * limitX + diy * limitY > 0 && after > before) {
                ix *= before / after;
                iy *= before / after;
                after = before;
            }
            if (after > VEL_I_MAX) {
                ix *= VEL_I_MAX / after;
                iy *= VEL_I_MAX / after;
            }
            cax = t.ax + kvXY * errX + ix + VEL_D * derX;
            cay = t.ay + kvXY * errY + iy + VEL_D * derY;
            // lean limit: keep the cross-track part first (ArduPilot's limit_accel_xy)
            limitX = limitY = 0;
            if (Shaping.norm(cax, cay) > aLimit) {
                limitX = cax;
                limitY = cay;
                double dvm = Shaping.norm(t.vx, t.vy);
                if (dvm < 1e-9) {
                    double m = Shaping.norm(cax, cay);
                    cax *= aLimit / m;
                    cay *= aLimit / m;
                } else {
                    double ux = t.vx / dvm;
                    double uy = t.vy / dvm;
                    double along = ux * cax + uy * cay;
                    double crossX = cax - ux * along;
                    double crossY = cay - uy * along;
                    double cross = Shaping.norm(crossX, crossY);
                    if (cross > aLimit) {
                        crossX *= aLimit / cross;
                        crossY *= aLimit / cross;
                        along = 0;
                    } else {
                        double am = Math.sqrt(Math.max(0, aLimit * aLimit - cross * cross));
                        along = clamp(along, -am, am);
                    }
                    cax = crossX + ux * along;
                    cay = crossY + uy * along;
                }
            }
            cmdX = cax;
            cmdY = cay;
        } else {
            cax = manualAx;
            cay = manualAy;
            double m = Shaping.norm(cax, cay);
            if (m > aLimit) {
                cax *= aLimit / m;
                cay *= aLimit / m;
            }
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

        w.atHeight(z);
        double rx = vx - w.wx;
        double ry = vy - w.wy;
        double rz = vz - w.wz;
        dragOf(rx, ry, rz);
        double ax = leanAx - dragX;
        double ay = leanAy - dragY;
        double az = thrust - G - dragZ;
        boolean onGround = z <= 0 && az <= 0;
        if (onGround) {
            ax = ay = az = 0;
            vx = vy = vz = 0;
            z = 0;
            ix = iy = iz = 0;
            resetPid = true;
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

    /**
     * Air drag of SITL's default multicopter frame (SIM_Frame: 3 kg, drag balancing a 45° lean at 15.08 m/s, a fifth
     * of it momentum drag of the rotors): along the thrust axis and across it, a quadratic part Kq·|v|·v per axis and
     * a rotor momentum part Km·sqrt(thrust)·v, for the air velocity (rx, ry, rz). Writes dragX/Y/Z (m/s², opposing).
     */
    private void dragOf(double rx, double ry, double rz) {
        double tx = leanAx;
        double ty = leanAy;
        double tz = Math.max(thrust, 0);
        double tm = Math.sqrt(tx * tx + ty * ty + tz * tz);
        double ux = 0;
        double uy = 0;
        double uz = 1;
        if (tm > 1e-6) {
            ux = tx / tm;
            uy = ty / tm;
            uz = tz / tm;
        }
        double along = rx * ux + ry * uy + rz * uz;
        double px = rx - ux * along;
        double py = ry - uy * along;
        double pz = rz - uz * along;
        double perp = Math.sqrt(px * px + py * py + pz * pz);
        double momentum = MOMENTUM_DRAG * Math.sqrt(tm);
        double kPerp = QUAD_DRAG_PER_M * perp + momentum;
        double kAlong = QUAD_DRAG_PER_M * Math.abs(along) + momentum;
        dragX = kPerp * px + kAlong * along * ux;
        dragY = kPerp * py + kAlong * along * uy;
        dragZ = kPerp * pz + kAlong * along * uz;
    }

    /**
     * Restarts the horizontal controller without a bump (ArduPilot's init_NE_controller): the velocity error filter
     * and derivative start afresh at the next step and the integrator takes the last commanded acceleration, so the
     * command continues from where it was.
     */
    public void initHorizontalController() {
        resetPid = true;
        ix = cmdX;
        iy = cmdY;
        if (Shaping.norm(ix, iy) > VEL_I_MAX) {
            double k = VEL_I_MAX / Shaping.norm(ix, iy);
            ix *= k;
            iy *= k;
        }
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
        return Shaping.norm(vx, vy);
    }

    public double lastAz() {
        return lastAz;
    }

    public double lastAccelHorizontal() {
        return Shaping.norm(lastAx, lastAy);
    }

    /** Puts the airframe at rest on the ground at the given local position (home). */
    public void placeOnGround(double px, double py, double headingDeg) {
        x = px;
        y = py;
        z = 0;
        vx = vy = vz = 0;
        leanAx = leanAy = thrust = 0;
        ix = iy = iz = 0;
        resetPid = true;
        yawDeg = headingDeg;
    }
}
