package org.ardusim.vehicle.mode;

import org.ardusim.vehicle.Vehicle;
import org.ardusim.vehicle.dynamics.Multicopter;
import org.ardusim.vehicle.dynamics.SCurve;
import org.ardusim.vehicle.dynamics.Shaping;
import org.ardusim.vehicle.dynamics.SplineCurve;
import org.ardusim.vehicle.dynamics.Target;
import org.ardusim.vehicle.param.ParamTable;

/**
 * Waypoint navigation, as ArduCopter's AC_WPNav: straight legs are snap-limited {@link SCurve}s between the
 * previous destination (the origin) and the new one, spline legs are {@link SplineCurve}s; each step moves the
 * position controller's {@link Target} along the current leg.
 *
 * <ul>
 *   <li>{@link #init} starts at the airframe's stopping point with the given speed (0: WPNAV_SPEED, whose later
 *       changes then apply in flight).</li>
 *   <li>{@link #setDestination} makes the previous destination the origin. When a next destination was given
 *       ({@link #setDestinationNext}, a "fast" waypoint), the next leg was already planned and may already be
 *       running: it becomes this leg as it is.</li>
 *   <li>A fast waypoint is reached half way through the corner (the legs overlap, see
 *       {@link SCurve#advanceTargetAlongTrack}); a stopping one when its leg has ended and the airframe is within
 *       WPNAV_RADIUS.</li>
 *   <li>{@link #setSpeedXY} (DO_CHANGE_SPEED) re-plans the running leg and the next one from now on.</li>
 *   <li>The leg's clock slows when the airframe falls behind the target along the track (track time scalar,
 *       filtered with WPNAV_ACCEL/WPNAV_JERK seconds).</li>
 * </ul>
 * S-curve limits: jerk WPNAV_JERK, snap WPNAV_JERK·π/(2·ATC_INPUT_TC) (bounded by ATC_ACCEL_R/P_MAX), halved —
 * ArduPilot's rule; speeds WPNAV_SPEED (or the DO_CHANGE_SPEED value), WPNAV_SPEED_UP/DN; accelerations
 * WPNAV_ACCEL, WPNAV_ACCEL_Z; corners WPNAV_ACCEL_C (0: twice WPNAV_ACCEL).
 */
public final class WpNav {
    static final int P_ATC_INPUT_TC = ParamTable.standard().require("ATC_INPUT_TC");
    static final int P_ATC_ACCEL_R_MAX = ParamTable.standard().require("ATC_ACCEL_R_MAX");
    static final int P_ATC_ACCEL_P_MAX = ParamTable.standard().require("ATC_ACCEL_P_MAX");
    static final int P_ATC_RATE_R_MAX = ParamTable.standard().require("ATC_RATE_R_MAX");
    static final int P_ATC_RATE_P_MAX = ParamTable.standard().require("ATC_RATE_P_MAX");
    static final int P_WPNAV_ACCEL_C = ParamTable.standard().require("WPNAV_ACCEL_C");
    private static final double SPEED_MIN_MPS = 0.1;
    private static final double RADIUS_MIN_M = 0.05;

    private final Vehicle v;
    private final SCurve prevLeg = new SCurve();
    private final SCurve thisLeg = new SCurve();
    private final SCurve nextLeg = new SCurve();
    private final SplineCurve splineThis = new SplineCurve();
    private final SplineCurve splineNext = new SplineCurve();
    private boolean thisIsSpline;
    private boolean nextIsSpline;
    private boolean fastWaypoint;
    private boolean reached = true;
    private boolean active;
    private double ox, oy, oz;
    private double dx, dy, dz;
    private double desiredSpeed;
    private boolean followSpeedParam;
    private double lastSpeedParam;
    private double offsetVel;
    private double offsetAccel;
    private double trackScalar = 1;
    private double jerkMax;
    private double snapMax;
    private double tanX, tanY, tanZ;

    WpNav(Vehicle v) {
        this.v = v;
    }

    // ---------------------------------------------------------------- set-up

    /**
     * Starts waypoint navigation at the airframe's stopping point (ArduPilot's wp_and_spline_init): the target rests
     * there, origin and destination are there. {@code speedMps} ≤ 0 uses WPNAV_SPEED and follows its changes.
     */
    public void init(double speedMps) {
        Multicopter b = v.body();
        double speed = speedMps > 0 ? speedMps : wpnavSpeed();
        v.target().resetToStoppingPoint(b, v.param(Vehicle.P_PSC_POSXY_P), v.wpAccel(), Math.max(speed, SPEED_MIN_MPS),
                v.param(Vehicle.P_PSC_POSZ_P), v.accelZ());
        b.initHorizontalController();
        Target t = v.target();
        initAt(speedMps, t.px, t.py, t.pz);
    }

    /** As {@link #init(double)} from a given point (the end of a take-off), the target resting there. */
    public void initAt(double speedMps, double x, double y, double z) {
        followSpeedParam = !(speedMps > 0);
        desiredSpeed = Math.max(followSpeedParam ? wpnavSpeed() : speedMps, SPEED_MIN_MPS);
        lastSpeedParam = wpnavSpeed();
        Target t = v.target();
        t.set(x, y, z, 0, 0, 0, 0, 0, 0);
        jerkAndSnap();
        prevLeg.clear();
        thisLeg.clear();
        nextLeg.clear();
        trackScalar = 1;
        reached = true;
        fastWaypoint = false;
        ox = dx = x;
        oy = dy = y;
        oz = dz = z;
        thisIsSpline = false;
        nextIsSpline = false;
        offsetVel = desiredSpeed;
        offsetAccel = 0;
        active = true;
    }

    private void jerkAndSnap() {
        double g = Multicopter.G;
        double wpJerk = Math.max(v.param(Vehicle.P_WPNAV_JERK), 0);
        if (wpJerk <= 0) {
            wpJerk = v.wpAccel();
        }
        double rateMax = Math.toRadians(Math.min(v.param(P_ATC_RATE_R_MAX), v.param(P_ATC_RATE_P_MAX)));
        jerkMax = rateMax > 0 ? Math.min(rateMax * g, wpJerk) : wpJerk;
        double tc = Math.max(v.param(P_ATC_INPUT_TC), 0.1);
        snapMax = jerkMax * Math.PI / (2 * tc);
        double accelMax = Math.toRadians(Math.min(v.param(P_ATC_ACCEL_R_MAX), v.param(P_ATC_ACCEL_P_MAX)) / 100.0) * g;
        if (accelMax > 0) {
            snapMax = Math.min(snapMax, accelMax);
        }
        snapMax *= 0.5;
    }

    /** Stops navigating (mode exit, another controller takes the target). */
    public void stop() {
        active = false;
    }

    public boolean active() {
        return active;
    }

    /** Changes the horizontal speed in flight: the running and the next straight leg are re-planned from now on. */
    public void setSpeedXY(double speedMps) {
        if (speedMps >= SPEED_MIN_MPS && desiredSpeed > 0) {
            offsetVel = speedMps * offsetVel / desiredSpeed;
            desiredSpeed = speedMps;
            if (thisIsSpline) {
                splineThis.setSpeedAccel(desiredSpeed, climbSpeed(), descentSpeed(), v.wpAccel(), v.accelZ());
            } else {
                thisLeg.setSpeedMax(desiredSpeed, climbSpeed(), descentSpeed());
            }
            if (nextIsSpline) {
                splineNext.setSpeedAccel(desiredSpeed, climbSpeed(), descentSpeed(), v.wpAccel(), v.accelZ());
            } else {
                nextLeg.setSpeedMax(desiredSpeed, climbSpeed(), descentSpeed());
            }
        }
    }

    public double speed() {
        return desiredSpeed;
    }

    /** A straight leg from the previous destination to this one (ArduPilot's set_wp_destination). */
    public void setDestination(double x, double y, double z) {
        if (!active || !reached) {
            init(desiredSpeed);
        }
        prevLeg.clear();
        double originSpeed = 0;
        ox = dx;
        oy = dy;
        oz = dz;
        Target t = v.target();
        if (thisIsSpline) {
            originSpeed = Math.sqrt(t.vx * t.vx + t.vy * t.vy + t.vz * t.vz);
        } else {
            prevLeg.copyFrom(thisLeg);
        }
        dx = x;
        dy = y;
        dz = z;
        if (fastWaypoint && !thisIsSpline && !nextIsSpline && !nextLeg.finished()) {
            thisLeg.copyFrom(nextLeg);
        } else {
            thisLeg.planTrack(ox, oy, oz, dx, dy, dz, desiredSpeed, climbSpeed(), descentSpeed(), v.wpAccel(),
                    v.accelZ(), snapMax, jerkMax);
            if (originSpeed != 0) {
                thisLeg.setOriginSpeedMax(originSpeed);
            }
        }
        thisIsSpline = false;
        nextLeg.clear();
        fastWaypoint = false;
        reached = false;
    }

    /** The destination after this one: the waypoint becomes a pass-through ("fast") waypoint. */
    public void setDestinationNext(double x, double y, double z) {
        nextLeg.planTrack(dx, dy, dz, x, y, z, desiredSpeed, climbSpeed(), descentSpeed(), v.wpAccel(), v.accelZ(),
                snapMax, jerkMax);
        if (thisIsSpline) {
            double entry = nextLeg.setOriginSpeedMax(splineThis.destinationSpeedMax());
            splineThis.setDestinationSpeedMax(entry);
        }
        nextIsSpline = false;
        fastWaypoint = true;
    }

    /**
     * A spline leg to (x, y, z), leaving toward the next destination (nx, ny, nz) — parallel to the next leg, or,
     * when the next leg is a spline too, parallel to the line from this leg's origin to the next destination. A next
     * destination equal to this one means the vehicle stops there.
     */
    public void setSplineDestination(double x, double y, double z, double nx, double ny, double nz,
                                     boolean nextSpline) {
        if (!active || !reached) {
            init(desiredSpeed);
        }
        splineThis.setSpeedAccel(desiredSpeed, climbSpeed(), descentSpeed(), v.wpAccel(), v.accelZ());
        if (fastWaypoint) {
            entryTangent();
        } else {
            tanX = tanY = tanZ = 0;
        }
        double ovx = tanX;
        double ovy = tanY;
        double ovz = tanZ;
        ox = dx;
        oy = dy;
        oz = dz;
        dx = x;
        dy = y;
        dz = z;
        if (nextSpline) {
            exitTangent(ox, oy, oz, nx, ny, nz);
        } else {
            exitTangent(dx, dy, dz, nx, ny, nz);
        }
        fastWaypoint = tanX != 0 || tanY != 0 || tanZ != 0;
        splineThis.setOriginAndDestination(ox, oy, oz, dx, dy, dz, ovx, ovy, ovz, tanX, tanY, tanZ);
        thisIsSpline = true;
        reached = false;
    }

    /** The next leg is a spline to (x, y, z) followed by (nnx, nny, nnz) (ArduPilot's set_spline_destination_next). */
    public void setSplineDestinationNext(double x, double y, double z, double nnx, double nny, double nnz,
                                         boolean nextNextSpline) {
        entryTangent();
        double ovx = tanX;
        double ovy = tanY;
        double ovz = tanZ;
        if (nextNextSpline) {
            exitTangent(dx, dy, dz, nnx, nny, nnz);
        } else {
            exitTangent(x, y, z, nnx, nny, nnz);
        }
        splineNext.setSpeedAccel(desiredSpeed, climbSpeed(), descentSpeed(), v.wpAccel(), v.accelZ());
        splineNext.setOriginAndDestination(dx, dy, dz, x, y, z, ovx, ovy, ovz, tanX, tanY, tanZ);
        nextIsSpline = true;
        fastWaypoint = true;
        if (!thisIsSpline) {
            thisLeg.setDestinationSpeedMax(splineNext.originSpeedMax());
        } else {
            splineThis.setDestinationSpeedMax(splineNext.originSpeedMax());
        }
    }

    /** Tangent a spline starting at this leg's destination enters with: this spline's exit, or this straight leg. */
    private void entryTangent() {
        if (thisIsSpline) {
            tanX = splineThis.destinationVelX();
            tanY = splineThis.destinationVelY();
            tanZ = splineThis.destinationVelZ();
        } else {
            exitTangent(ox, oy, oz, dx, dy, dz);
        }
    }

    private void exitTangent(double fromX, double fromY, double fromZ, double toX, double toY, double toZ) {
        tanX = toX - fromX;
        tanY = toY - fromY;
        tanZ = toZ - fromZ;
    }

    // ---------------------------------------------------------------- the step

    /** One step of waypoint navigation (ArduPilot's update_wpnav): moves the target along the current leg. */
    public void update(double dt) {
        if (followSpeedParam) {
            double p = wpnavSpeed();
            if (p != lastSpeedParam) {
                setSpeedXY(p);
                lastSpeedParam = p;
            }
        }
        Target t = v.target();
        Multicopter b = v.body();
        // slow the leg's clock when the airframe lags the target along the track
        double tvx = t.vx;
        double tvy = t.vy;
        double tvz = t.vz;
        double tvLen = Math.sqrt(tvx * tvx + tvy * tvy + tvz * tvz);
        double scalar = 1;
        if (tvLen > 0) {
            double ux = tvx / tvLen;
            double uy = tvy / tvLen;
            double uz = tvz / tvLen;
            double err = (t.px - b.x) * ux + (t.py - b.y) * uy + (t.pz - b.z) * uz;
            double vel = b.vx * ux + b.vy * uy + b.vz * uz;
            scalar = Shaping.clamp(0.05 + (vel - v.param(Vehicle.P_PSC_POSXY_P) * err) / tvLen, 0, 1);
        }
        double velScalar = 1;
        if (desiredSpeed > 0) {
            offsetVel += offsetAccel * dt;
            offsetAccel = Shaping.shapeVelAccel(desiredSpeed, 0, offsetVel, offsetAccel, -v.wpAccel(), v.wpAccel(),
                    v.jerkXY(), dt, true);
            velScalar = offsetVel / desiredSpeed;
        }
        double wpJerk = v.param(Vehicle.P_WPNAV_JERK);
        double tc = wpJerk > 0 ? v.wpAccel() / wpJerk : 1;
        trackScalar += (scalar - trackScalar) * (dt / tc);
        double step = trackScalar * velScalar * dt;

        boolean finished;
        if (!thisIsSpline) {
            t.set(ox, oy, oz, 0, 0, 0, 0, 0, 0);
            finished = thisLeg.advanceTargetAlongTrack(prevLeg, nextLeg, radius(), cornerAccel(), fastWaypoint, step, t);
        } else {
            splineThis.advanceTargetAlongTrack(step, t);
            t.ax = t.ay = t.az = 0;
            finished = splineThis.reachedDestination();
        }
        double vLen = Math.sqrt(t.vx * t.vx + t.vy * t.vy + t.vz * t.vz);
        double offX = 0;
        double offY = 0;
        double offZ = 0;
        if (vLen > 0) {
            double k = offsetAccel * vLen / desiredSpeed / vLen;
            offX = t.vx * k;
            offY = t.vy * k;
            offZ = t.vz * k;
        }
        t.vx *= velScalar;
        t.vy *= velScalar;
        t.vz *= velScalar;
        double s2 = velScalar * velScalar;
        t.ax = t.ax * s2 + offX;
        t.ay = t.ay * s2 + offY;
        t.az = t.az * s2 + offZ;
        if (!reached && finished) {
            if (fastWaypoint) {
                reached = true;
            } else {
                double ex = b.x - dx;
                double ey = b.y - dy;
                double ez = b.z - dz;
                double r = radius();
                if (ex * ex + ey * ey + ez * ez <= r * r) {
                    reached = true;
                }
            }
        }
    }

    /** The destination has been reached (see the class comment). */
    public boolean reached() {
        return reached;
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

    /** Horizontal distance from the airframe to the destination (m). */
    public double distanceToDestination() {
        return Shaping.norm(dx - v.body().x, dy - v.body().y);
    }

    /** Bearing (deg) from the airframe to the destination. */
    public double bearingToDestinationDeg() {
        return (Math.toDegrees(Math.atan2(dy - v.body().y, dx - v.body().x)) + 360) % 360;
    }

    /** The waypoint radius (WPNAV_RADIUS, at least 5 cm). */
    public double radius() {
        return Math.max(v.param(Vehicle.P_WPNAV_RADIUS) / 100.0, RADIUS_MIN_M);
    }

    private double cornerAccel() {
        double c = v.param(P_WPNAV_ACCEL_C) / 100.0;
        return c > 0 ? c : 2 * v.wpAccel();
    }

    private double wpnavSpeed() {
        return Math.max(v.param(Vehicle.P_WPNAV_SPEED) / 100.0, SPEED_MIN_MPS);
    }

    private double climbSpeed() {
        return v.climbSpeed();
    }

    private double descentSpeed() {
        return v.descentSpeed();
    }

    // views for tests
    SCurve thisLeg() {
        return thisLeg;
    }

    boolean fastWaypoint() {
        return fastWaypoint;
    }
}
