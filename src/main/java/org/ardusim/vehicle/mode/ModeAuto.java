package org.ardusim.vehicle.mode;

import org.ardusim.mavlink.CopterMode;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mavlink.MavSeverity;
import org.ardusim.vehicle.Vehicle;
import org.ardusim.vehicle.dynamics.Target;
import org.ardusim.vehicle.mission.MissionItem;
import org.ardusim.vehicle.mission.MissionRunner;

/**
 * AUTO (3): executes the stored mission; {@link MissionRunner} sequences it, this class starts and verifies each
 * command as ArduCopter's mode_auto does.
 *
 * <ul>
 *   <li>NAV_WAYPOINT: a straight {@link WpNav} leg from the previous destination; without a hold time (param1) and
 *       followed by a WAYPOINT, LOITER_UNLIM or LOITER_TIME, the next leg is planned at once and the corner is flown
 *       through (reached half way through the turn); followed by a spline, the leg ends at the spline's entry speed;
 *       otherwise it stops. Complete when reached and the hold time has passed.</li>
 *   <li>NAV_SPLINE_WAYPOINT: a {@link org.ardusim.vehicle.dynamics.SplineCurve} leg, leaving parallel to the next
 *       leg.</li>
 *   <li>NAV_LOITER_TURNS: fly to the closest point of the circle (when more than 3 m from it), then circle
 *       ({@link CircleNav}) until the turns are done; radius param3 (negative: counter-clockwise; 0: CIRCLE_RADIUS),
 *       turns param1 (whole turns as ArduPilot stores them).</li>
 *   <li>NAV_LOITER_UNLIM / NAV_LOITER_TIME: fly to the point and hold (for param1 s).</li>
 *   <li>NAV_RETURN_TO_LAUNCH: RTL inside AUTO (the mode stays AUTO, as ArduCopter).</li>
 *   <li>NAV_LAND: fly to the item's position at the current altitude (unless 0, 0), then land.</li>
 *   <li>DO_CHANGE_SPEED (run by the sequencer when the previous navigation item completes): changes the speed of
 *       the legs being flown and planned.</li>
 * </ul>
 */
public final class ModeAuto extends Mode implements MissionRunner.Executor {
    /** What the current command is doing. */
    public enum SubMode { WAITING, TAKEOFF, WP, CIRCLE_MOVE_TO_EDGE, CIRCLE, LOITER, RTL, LAND_APPROACH, LAND, DONE }

    /** Within this distance of the circle (m) circling starts where the vehicle is, without a leg to the edge. */
    private static final double CIRCLE_EDGE_LEG_MIN_M = 3.0;
    private final WpNav wp;
    private final RtlNav rtl;
    private final LandNav land;
    private final CircleNav circle;
    private final double[] edge = new double[2];
    private static final String[] STATES = java.util.Arrays.stream(SubMode.values())
            .map(x -> "AUTO/" + x).toArray(String[]::new);
    private SubMode sub = SubMode.WAITING;
    private boolean started;
    private boolean completeNow;
    /** Seconds to hold once the destination is reached (Double.MAX_VALUE: forever). */
    private double holdS;
    private double heldS;
    private boolean holding;
    private double circleTurns;
    private double hx, hy, hz;
    private double takeoffZ;
    /** A take-off just completed: the next leg starts from its end point (ArduPilot's take-off completion position). */
    private boolean fromTakeoff;
    private boolean afterTakeoff;
    private int currentSeq;
    /** DO_CHANGE_SPEED of this mission (m/s), 0 when none: survives re-initialisations of the waypoint controller. */
    private double speedOverride;
    private double lastVehicleSpeed;

    ModeAuto(Vehicle v) {
        super(v);
        wp = new WpNav(v);
        rtl = new RtlNav(v, wp);
        land = new LandNav(v);
        circle = new CircleNav(v);
    }

    @Override
    public CopterMode id() {
        return CopterMode.AUTO;
    }

    @Override
    public String init(boolean ignoreChecks) {
        MissionRunner r = v.missionRunner();
        if (!r.hasNavItems() && !ignoreChecks) {
            return "init failed";
        }
        if (v.armed() && v.landed() && r.hasNavItems()) {
            MissionItem first = r.item(Math.max(1, Math.min(r.current(), r.size() - 1)));
            if (first.command() != MavCmd.NAV_TAKEOFF) {
                v.statustext(MavSeverity.CRITICAL, "Auto: Missing Takeoff Cmd");
                return "init failed";
            }
        }
        v.target().resetTo(v.body());
        speedOverride = 0;
        lastVehicleSpeed = v.wpSpeed();
        if (!v.landed()) {
            wp.init(0);
        } else {
            wp.stop();
        }
        started = false;
        sub = SubMode.WAITING;
        return null;
    }

    @Override
    public void exit() {
        wp.stop();
        rtl.stop();
        v.resetNavigationSpeeds();
        v.missionRunner().stop();
        started = false;
    }

    /** Restarts the mission at {@code seq} (MISSION_SET_CURRENT while in AUTO). */
    public void restartAt(int seq) {
        wp.stop();
        v.target().resetTo(v.body());
        if (started) {
            begin(seq);
        }
    }

    @Override
    public void missionCurrentChanged(int seq) {
        restartAt(seq);
    }

    @Override
    public void missionReplaced() {
        restartAt(v.missionRunner().current());
    }

    @Override
    protected boolean hasNavigationSpeeds() {
        return true;
    }

    private void begin(int seq) {
        started = true;
        if (!v.missionRunner().startFrom(seq, this)) {
            missionComplete();
        }
    }

    @Override
    public void run(double dt) {
        if (!v.armed()) {
            if (!started && !v.missionRunner().hasNavItems()) {
                begin(1); // as ArduCopter: AUTO entered disarmed without a mission completes it at once
            }
            v.groundIdle();
            return;
        }
        if (!started) {
            begin(v.missionRunner().resumeFrom());
        }
        if (completeNow) {
            completeNow = false;
            reached();
        }
        followSpeedCommands();
        Target t = v.target();
        switch (sub) {
            case TAKEOFF:
                v.flyTarget();
                t.shapeXYToPosition(hx, hy, v.wpSpeed(), v.wpAccel(), v.jerkXY(), dt);
                t.shapeZToAltitude(takeoffZ, v.climbSpeed(), v.descentSpeed(), v.accelZ(), v.jerkZ(), dt);
                if (Math.abs(t.pz - takeoffZ) < 0.02 && Math.abs(t.vz) < 0.05) {
                    fromTakeoff = true;
                    reached();
                }
                break;
            case WP:
                v.flyTarget();
                wp.update(dt);
                autoYawAlongTrack();
                if (wp.reached()) {
                    holdTimer(dt);
                }
                break;
            case CIRCLE_MOVE_TO_EDGE:
                v.flyTarget();
                wp.update(dt);
                autoYawAlongTrack();
                if (wp.reached()) {
                    startCircling();
                }
                break;
            case CIRCLE:
                v.flyTarget();
                circle.update(dt);
                v.autoYaw(circle.yawDeg());
                if (circle.turns() >= circleTurns) {
                    reached();
                }
                break;
            case LOITER:
                hold(dt);
                heldS += dt;
                if (heldS >= holdS) {
                    reached();
                }
                break;
            case RTL:
                if (rtl.state() == RtlNav.State.LAND && v.landed() && v.spooledDownAfterLanding()) {
                    reached(); // ArduCopter's verify_RTL: landed at ground idle; the mission then ends and disarms
                } else {
                    rtl.run(dt);
                }
                break;
            case LAND_APPROACH:
                v.flyTarget();
                wp.update(dt);
                if (wp.reached()) {
                    sub = SubMode.LAND;
                    wp.stop();
                    land.start(wp.destX(), wp.destY(), true);
                }
                break;
            case LAND:
                land.run(dt);
                break;
            case DONE:
                if (v.landed()) {
                    if (v.armed()) {
                        v.disarm("Mission complete, landed");
                    }
                    v.groundIdle();
                } else {
                    hold(dt);
                }
                break;
            default:
                if (v.landed()) {
                    v.groundIdle();
                } else {
                    hold(dt);
                }
                break;
        }
    }

    /** A speed change from the GCS (MAV_CMD_DO_CHANGE_SPEED) applies to the legs in flight, as ArduCopter. */
    private void followSpeedCommands() {
        double s = v.wpSpeed();
        if (s != lastVehicleSpeed) {
            lastVehicleSpeed = s;
            if (sub != SubMode.RTL && wp.active()) {
                wp.setSpeedXY(s);
            }
        }
    }

    private void holdTimer(double dt) {
        if (!holding) {
            holding = true;
            heldS = 0;
        }
        // ArduPilot counts whole seconds of hold
        if (Math.floor(heldS) >= holdS) {
            reached();
            return;
        }
        heldS += dt;
    }

    /** Holds where the target is: on the waypoint controller when it runs, else by position shaping. */
    private void hold(double dt) {
        v.flyTarget();
        if (wp.active()) {
            wp.update(dt);
            return;
        }
        Target t = v.target();
        t.shapeXYToPosition(hx, hy, v.wpSpeed(), v.wpAccel(), v.jerkXY(), dt);
        t.shapeZToAltitude(hz, v.climbSpeed(), v.descentSpeed(), v.accelZ(), v.jerkZ(), dt);
    }

    private void autoYawAlongTrack() {
        int beh = (int) v.param(Vehicle.P_WP_YAW_BEHAVIOR);
        if (beh == 0 || wp.distanceToDestination() < 2) {
            return;
        }
        Target t = v.target();
        if (Math.hypot(t.vx, t.vy) > 1) {
            v.autoYaw(Math.toDegrees(Math.atan2(t.vy, t.vx)));
        } else {
            v.autoYaw(wp.bearingToDestinationDeg());
        }
    }

    private void reached() {
        v.missionItemReached(currentSeq);
        if (!v.missionRunner().advance(this)) {
            missionComplete();
        }
    }

    private void missionComplete() {
        Target t = v.target();
        hx = t.px;
        hy = t.py;
        hz = t.pz;
        if (!v.landed()) {
            // ArduCopter loiters where it stops
            wp.init(speedOverride);
        } else {
            wp.stop();
        }
        sub = SubMode.DONE;
        v.missionComplete();
    }

    // ---------------------------------------------------------------- starting commands

    @Override
    public void startNav(MissionItem it) {
        currentSeq = it.seq();
        v.missionCurrentChanged(it.seq());
        afterTakeoff = fromTakeoff;
        fromTakeoff = false;
        holdS = 0;
        heldS = 0;
        holding = false;
        switch (it.command()) {
            case MavCmd.NAV_TAKEOFF:
                startTakeoff(it);
                break;
            case MavCmd.NAV_WAYPOINT: {
                wpStart(it);
                holdS = holdSeconds(it);
                setNextWp(it);
                sub = SubMode.WP;
                break;
            }
            case MavCmd.NAV_SPLINE_WAYPOINT:
                startSpline(it);
                holdS = holdSeconds(it);
                setNextWp(it);
                sub = SubMode.WP;
                break;
            case MavCmd.NAV_LOITER_UNLIM:
                wpStart(it);
                holdS = Double.MAX_VALUE;
                sub = SubMode.WP;
                break;
            case MavCmd.NAV_LOITER_TIME:
                wpStart(it);
                holdS = holdSeconds(it);
                sub = SubMode.WP;
                break;
            case MavCmd.NAV_LOITER_TURNS:
                startCircle(it);
                break;
            case MavCmd.NAV_DELAY: {
                Target t = v.target();
                hx = t.px;
                hy = t.py;
                hz = t.pz;
                holdS = Math.max(0, it.param1());
                sub = SubMode.LOITER;
                break;
            }
            case MavCmd.NAV_RETURN_TO_LAUNCH:
                rtl.start();
                sub = SubMode.RTL;
                break;
            case MavCmd.NAV_LAND:
                if (it.latE7() != 0 || it.lonE7() != 0) {
                    wpEnsureActive();
                    wp.setDestination(v.northOf(it.latE7()), v.eastOf(it.lonE7()), v.body().z);
                    sub = SubMode.LAND_APPROACH;
                } else {
                    wp.stop();
                    land.start(v.body().x, v.body().y, true);
                    sub = SubMode.LAND;
                }
                break;
            default:
                completeNow = true;
                break;
        }
    }

    private void startTakeoff(MissionItem it) {
        wp.stop();
        hx = v.body().x;
        hy = v.body().y;
        takeoffZ = v.homeZ() + Math.max(1, it.altM());
        if (v.landed()) {
            v.setLanded(false);
            v.target().resetTo(v.body());
        }
        sub = SubMode.TAKEOFF;
        if (v.body().z >= takeoffZ - 0.5) {
            hz = v.body().z;
            takeoffZ = Math.max(takeoffZ, hz);
            fromTakeoff = true;
            completeNow = true;
            sub = SubMode.LOITER;
            holdS = Double.MAX_VALUE;
        }
    }

    /** Hold time of a waypoint as ArduPilot stores it: whole seconds (param1 truncated to 0..65535). */
    private static double holdSeconds(MissionItem it) {
        return Math.max(0, Math.min(65535, Math.floor(it.param1())));
    }

    /** ArduPilot's wp_start: the waypoint controller starts (at the take-off's end, or the stopping point) if idle. */
    private void wpEnsureActive() {
        if (!wp.active()) {
            if (afterTakeoff) {
                wp.initAt(speedOverride, hx, hy, takeoffZ);
            } else {
                wp.init(speedOverride);
            }
        }
    }

    private void wpStart(MissionItem it) {
        wpEnsureActive();
        wp.setDestination(xOf(it, defaultX()), yOf(it, defaultY()), zOf(it, defaultZ()));
    }

    /** Where an item with latitude/longitude (or altitude) 0 goes: the last destination if reached, else here. */
    private double defaultX() {
        return wp.active() && wp.reached() ? wp.destX() : v.body().x;
    }

    private double defaultY() {
        return wp.active() && wp.reached() ? wp.destY() : v.body().y;
    }

    private double defaultZ() {
        return wp.active() && wp.reached() ? wp.destZ() : v.body().z;
    }

    private double xOf(MissionItem it, double dflt) {
        return it.latE7() == 0 && it.lonE7() == 0 ? dflt : v.northOf(it.latE7());
    }

    private double yOf(MissionItem it, double dflt) {
        return it.latE7() == 0 && it.lonE7() == 0 ? dflt : v.eastOf(it.lonE7());
    }

    private double zOf(MissionItem it, double dflt) {
        return it.altM() == 0 ? dflt : v.zOf(it.frame(), it.altM());
    }

    /** ArduPilot's set_next_wp: plan through the waypoint when the vehicle does not stop there. */
    private void setNextWp(MissionItem it) {
        if (holdSeconds(it) > 0) {
            return;
        }
        MissionItem next = v.missionRunner().peekNavAfter(it.seq());
        if (next == null) {
            return;
        }
        double x = wp.destX();
        double y = wp.destY();
        double z = wp.destZ();
        switch (next.command()) {
            case MavCmd.NAV_WAYPOINT:
            case MavCmd.NAV_LOITER_UNLIM:
            case MavCmd.NAV_LOITER_TIME:
                wp.setDestinationNext(xOf(next, x), yOf(next, y), zOf(next, z));
                break;
            case MavCmd.NAV_SPLINE_WAYPOINT: {
                double nx = xOf(next, x);
                double ny = yOf(next, y);
                double nz = zOf(next, z);
                MissionItem after = holdSeconds(next) == 0 ? v.missionRunner().peekNavAfter(next.seq()) : null;
                if (after != null) {
                    wp.setSplineDestinationNext(nx, ny, nz, xOf(after, nx), yOf(after, ny), zOf(after, nz),
                            after.command() == MavCmd.NAV_SPLINE_WAYPOINT);
                } else {
                    wp.setSplineDestinationNext(nx, ny, nz, nx, ny, nz, false);
                }
                break;
            }
            default:
                // LAND, LOITER_TURNS, RTL, TAKEOFF, anything else: stop at this waypoint
                break;
        }
    }

    private void startSpline(MissionItem it) {
        wpEnsureActive();
        double x = xOf(it, defaultX());
        double y = yOf(it, defaultY());
        double z = zOf(it, defaultZ());
        MissionItem next = holdSeconds(it) == 0 ? v.missionRunner().peekNavAfter(it.seq()) : null;
        if (next != null) {
            wp.setSplineDestination(x, y, z, xOf(next, x), yOf(next, y), zOf(next, z),
                    next.command() == MavCmd.NAV_SPLINE_WAYPOINT);
        } else {
            wp.setSplineDestination(x, y, z, x, y, z, false);
        }
    }

    private void startCircle(MissionItem it) {
        double cx = xOf(it, v.body().x);
        double cy = yOf(it, v.body().y);
        double cz = zOf(it, v.body().z);
        // ArduPilot keeps whole turns (or 1/256ths below one) and a radius in whole metres up to 255, tens above
        double p1 = it.param1();
        circleTurns = p1 > 0 && p1 < 1 ? Math.floor(p1 * 256) / 256 : Math.min(255, Math.floor(Math.max(0, p1)));
        double r = Math.abs(it.param3());
        double radius = r <= 255 ? Math.floor(r) : Math.min(255, Math.floor(r * 0.1)) * 10;
        circle.setCircle(cx, cy, cz, radius, it.param3() < 0);
        double dist = circle.closestPoint(edge);
        if (dist > CIRCLE_EDGE_LEG_MIN_M) {
            wpEnsureActive();
            wp.setDestination(edge[0], edge[1], cz);
            sub = SubMode.CIRCLE_MOVE_TO_EDGE;
        } else {
            startCircling();
        }
    }

    private void startCircling() {
        wp.stop();
        circle.start();
        sub = SubMode.CIRCLE;
    }

    @Override
    public void runDo(MissionItem it) {
        if (it.command() == MavCmd.DO_CHANGE_SPEED && it.param2() > 0 && (it.param1() == 0 || it.param1() == 1)) {
            speedOverride = it.param2();
            if (wp.active()) {
                wp.setSpeedXY(speedOverride);
            }
        }
        v.runMissionDo(it);
        lastVehicleSpeed = v.wpSpeed();
    }

    @Override
    public void jumped(MissionItem jump, int runs) {
        v.missionJumped(jump, runs);
    }

    public SubMode subMode() {
        return sub;
    }

    @Override
    public String state() {
        return STATES[sub.ordinal()];
    }

    @Override
    public boolean requiresPosition() {
        return true;
    }

    @Override
    public boolean allowsArming() {
        return ((int) v.param(Vehicle.P_AUTO_OPTIONS) & 1) != 0;
    }

    @Override
    public boolean isAutopilot() {
        return true;
    }

    @Override
    public boolean isTakingOff() {
        return sub == SubMode.TAKEOFF;
    }

    /** ArduCopter's ModeAuto::is_landing: a NAV_LAND (also its approach), or the landing of an RTL item. */
    @Override
    public boolean isLanding() {
        return sub == SubMode.LAND || sub == SubMode.LAND_APPROACH
                || (sub == SubMode.RTL && rtl.state() == RtlNav.State.LAND);
    }
}
