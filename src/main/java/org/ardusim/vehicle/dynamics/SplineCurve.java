package org.ardusim.vehicle.dynamics;

/**
 * A spline leg between two waypoints, as ArduPilot's SPLINE_WAYPOINT legs (AP_Math SplineCurve): a cubic Hermite
 * curve p(u), u ∈ [0, 1], from the origin to the destination with given end tangents, flown at a speed that
 *
 * <ul>
 *   <li>never exceeds the speed limits along the curve's direction ({@link Shaping#kinematicLimit});</li>
 *   <li>keeps the lateral acceleration v²·κ within half the acceleration limit (slower where it bends);</li>
 *   <li>can still slow to the destination speed with half the acceleration limit;</li>
 *   <li>changes by at most half the acceleration limit per second (no jerk shaping; the target has no
 *       acceleration).</li>
 * </ul>
 * The end tangents are scaled down when they are together longer than 4× the chord, to keep the curve from looping.
 * Each step advances u by the distance speed·dt divided by |p'(u)|. Mutable, reused; no allocation.
 */
public final class SplineCurve {
    /** Tangents longer than this multiple of the chord (together) are scaled down. */
    private static final double TANGENT_FACTOR = 4.0;
    /** Share of the acceleration limit usable along the curve. */
    private static final double TANGENTIAL_ACCEL_SHARE = 0.5;
    /** Share of the acceleration limit usable across the curve. */
    private static final double LATERAL_ACCEL_SHARE = 0.5;
    private static final double EPS = Shaping.EPS;

    private double ox, oy, oz, dx, dy, dz;
    private double ovx, ovy, ovz, dvx, dvy, dvz;
    // Hermite coefficients: p(u) = c0 + c1 u + c2 u² + c3 u³
    private double c0x, c0y, c0z, c1x, c1y, c1z, c2x, c2y, c2z, c3x, c3y, c3z;
    private double u;
    private double speedXY, speedUp, speedDown, accelXY, accelZ;
    private double originSpeedMax;
    private double destinationSpeedMax;
    private boolean reached = true;
    private boolean zeroLength = true;
    // outputs of sample()
    private double stepU, posX, posY, posZ, unitX, unitY, unitZ, speedLimit, accelLimit;

    public void setSpeedAccel(double speedXYMps, double speedUpMps, double speedDownMps, double accelXYMss,
                              double accelZMss) {
        speedXY = Math.abs(speedXYMps);
        speedUp = Math.abs(speedUpMps);
        speedDown = Math.abs(speedDownMps);
        accelXY = Math.abs(accelXYMss);
        accelZ = Math.abs(accelZMss);
    }

    /** Plans the curve from origin to destination with the given end velocities (their directions are the tangents). */
    public void setOriginAndDestination(double oxM, double oyM, double ozM, double dxM, double dyM, double dzM,
                                        double originVx, double originVy, double originVz,
                                        double destVx, double destVy, double destVz) {
        ox = oxM;
        oy = oyM;
        oz = ozM;
        dx = dxM;
        dy = dyM;
        dz = dzM;
        double cx = dx - ox;
        double cy = dy - oy;
        double cz = dz - oz;
        zeroLength = cx * cx + cy * cy + cz * cz < EPS;
        if (zeroLength) {
            u = 1;
            ovx = ovy = ovz = dvx = dvy = dvz = 0;
            reached = true;
            originSpeedMax = destinationSpeedMax = 0;
            return;
        }
        ovx = originVx;
        ovy = originVy;
        ovz = originVz;
        dvx = destVx;
        dvy = destVy;
        dvz = destVz;
        reached = false;
        u = 0;
        double velLen = Math.sqrt(ovx * ovx + ovy * ovy + ovz * ovz) + Math.sqrt(dvx * dvx + dvy * dvy + dvz * dvz);
        double posLen = Math.sqrt(cx * cx + cy * cy + cz * cz) * TANGENT_FACTOR;
        double k = velLen > posLen ? posLen / velLen : 1;
        solve(ovx * k, ovy * k, ovz * k, dvx * k, dvy * k, dvz * k);
        sample(0, 0, true);
        originSpeedMax = speedLimit;
        if (dvx == 0 && dvy == 0 && dvz == 0) {
            destinationSpeedMax = 0;
        } else {
            // at the destination itself only the curve's own limits count (ArduPilot computes this limit into the
            // very variable its braking rule reads, which cancels that rule)
            sample(1, 0, false);
            destinationSpeedMax = speedLimit;
        }
    }

    private void solve(double ax0, double ay0, double az0, double ax1, double ay1, double az1) {
        c0x = ox;
        c0y = oy;
        c0z = oz;
        c1x = ax0;
        c1y = ay0;
        c1z = az0;
        c2x = -3 * ox - 2 * ax0 + 3 * dx - ax1;
        c2y = -3 * oy - 2 * ay0 + 3 * dy - ay1;
        c2z = -3 * oz - 2 * az0 + 3 * dz - az1;
        c3x = 2 * ox + ax0 - 2 * dx + ax1;
        c3y = 2 * oy + ay0 - 2 * dy + ay1;
        c3z = 2 * oz + az0 - 2 * dz + az1;
    }

    /**
     * Moves the target one step along the curve: {@code out}'s velocity is the current target velocity on entry;
     * on return its position is on the curve and its velocity along the curve at the new speed. Its acceleration is
     * left as it is (the caller clears it).
     */
    public void advanceTargetAlongTrack(double dt, Target out) {
        if (zeroLength) {
            out.px = dx;
            out.py = dy;
            out.pz = dz;
            out.vx = out.vy = out.vz = 0;
            return;
        }
        double speed = Math.sqrt(out.vx * out.vx + out.vy * out.vy + out.vz * out.vz);
        sample(u, speed * dt, true);
        out.px = posX;
        out.py = posY;
        out.pz = posZ;
        speed = Shaping.clamp(speedLimit, speed - accelLimit * dt, speed + accelLimit * dt);
        out.vx = unitX * speed;
        out.vy = unitY * speed;
        out.vz = unitZ * speed;
        u += stepU;
        if (u >= 1) {
            u = 1;
            reached = true;
        }
    }

    /**
     * Position, direction, parameter step for {@code dist} and the speed/acceleration limits at parameter t; with
     * {@code brake} the speed also allows slowing to the destination speed at half the acceleration limit.
     */
    private void sample(double t, double dist, boolean brake) {
        stepU = 0;
        unitX = unitY = unitZ = 0;
        speedLimit = 0;
        accelLimit = 0;
        double t2 = t * t;
        double t3 = t2 * t;
        posX = c0x + c1x * t + c2x * t2 + c3x * t3;
        posY = c0y + c1y * t + c2y * t2 + c3y * t3;
        posZ = c0z + c1z * t + c2z * t2 + c3z * t3;
        double vx = c1x + 2 * c2x * t + 3 * c3x * t2;
        double vy = c1y + 2 * c2y * t + 3 * c3y * t2;
        double vz = c1z + 2 * c2z * t + 3 * c3z * t2;
        double ax = 2 * c2x + 6 * c3x * t;
        double ay = 2 * c2y + 6 * c3y * t;
        double az = 2 * c2z + 6 * c3z * t;
        double jx = 6 * c3x;
        double jy = 6 * c3y;
        double jz = 6 * c3z;
        double vLen = Math.sqrt(vx * vx + vy * vy + vz * vz);
        double aLen = Math.sqrt(ax * ax + ay * ay + az * az);
        if (vLen < EPS && aLen < EPS && Math.sqrt(jx * jx + jy * jy + jz * jz) < EPS) {
            reached = true;
            return;
        }
        if (vLen < EPS) {
            if (aLen < EPS) {
                double jLen = Math.sqrt(jx * jx + jy * jy + jz * jz);
                unitX = jx / jLen;
                unitY = jy / jLen;
                unitZ = jz / jLen;
                stepU = Math.cbrt(6 * dist / jLen);
            } else {
                unitX = ax / aLen;
                unitY = ay / aLen;
                unitZ = az / aLen;
                stepU = Math.sqrt(Math.max(0, 2 * dist / aLen));
            }
        } else {
            unitX = vx / vLen;
            unitY = vy / vLen;
            unitZ = vz / vLen;
            stepU = dist / vLen;
        }
        double along = ax * unitX + ay * unitY + az * unitZ;
        double nx = ax - unitX * along;
        double ny = ay - unitY * along;
        double nz = az - unitZ * along;
        double nLen = Math.sqrt(nx * nx + ny * ny + nz * nz);
        double tangentialMax = Shaping.kinematicLimit(unitX, unitY, unitZ, speedXY, speedUp, speedDown);
        double normalMax = LATERAL_ACCEL_SHARE * Shaping.kinematicLimit(nx, ny, nz, accelXY, accelZ, accelZ);
        if (tangentialMax < EPS) {
            reached = true;
            return;
        }
        if (normalMax > EPS && nLen > EPS && vLen > EPS
                && nLen / normalMax > (vLen / tangentialMax) * (vLen / tangentialMax)) {
            speedLimit = vLen / Math.sqrt(nLen / normalMax);
        } else {
            speedLimit = tangentialMax;
        }
        accelLimit = TANGENTIAL_ACCEL_SHARE * Shaping.kinematicLimit(unitX, unitY, unitZ, accelXY, accelZ, accelZ);
        if (accelLimit < EPS) {
            reached = true;
            return;
        }
        if (!brake) {
            return;
        }
        double ex = dx - posX;
        double ey = dy - posY;
        double ez = dz - posZ;
        double toGo = Math.sqrt(ex * ex + ey * ey + ez * ez);
        speedLimit = Math.min(speedLimit, Math.sqrt(Math.max(0,
                2 * accelLimit * (toGo + destinationSpeedMax * destinationSpeedMax / (2 * accelLimit)))));
    }

    public boolean reachedDestination() {
        return reached;
    }

    /** The tangent at the destination as given (the next leg's entry direction). */
    public double destinationVelX() {
        return dvx;
    }

    public double destinationVelY() {
        return dvy;
    }

    public double destinationVelZ() {
        return dvz;
    }

    public double originSpeedMax() {
        return originSpeedMax;
    }

    public double destinationSpeedMax() {
        return destinationSpeedMax;
    }

    /** Lowers (never raises) the speed at the destination, to match the next leg's entry speed. */
    public void setDestinationSpeedMax(double speed) {
        destinationSpeedMax = Math.min(destinationSpeedMax, speed);
    }

    /** Curve parameter 0..1 reached so far. */
    public double progress() {
        return u;
    }
}
