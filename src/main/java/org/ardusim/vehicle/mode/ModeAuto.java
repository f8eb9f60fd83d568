package org.ardusim.vehicle.mode;

import org.ardusim.mavlink.CopterMode;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mavlink.MavSeverity;
import org.ardusim.vehicle.Vehicle;
import org.ardusim.vehicle.dynamics.Target;
import org.ardusim.vehicle.mission.MissionItem;
import org.ardusim.vehicle.mission.MissionRunner;

/**
 * AUTO (3): executes the stored mission; {@link MissionRunner} sequences it, this class executes each command.
 * NAV_WAYPOINT and NAV_SPLINE_WAYPOINT are straight S-curve legs (splines are not curved), with hold time (param1)
 * and acceptance radius (param2, else WPNAV_RADIUS); a waypoint without hold followed by another waypoint is passed
 * without stopping (the legs blend at the corner). NAV_LOITER_TURNS holds over its centre for as long as the turns
 * would take instead of circling. NAV_RETURN_TO_LAUNCH runs RTL inside AUTO (the mode stays AUTO, as ArduCopter).
 */
public final class ModeAuto extends Mode implements MissionRunner.Executor {
    /** What the current command is doing. */
    public enum SubMode { WAITING, TAKEOFF, WP, LOITER, RTL, LAND_APPROACH, LAND, DONE }

    /**
     * Corner blending: the next leg of a pass-through waypoint starts when the time left on this leg falls below
     * this fraction of its acceleration-phase time (or the target is within the acceptance radius). ArduCopter starts
     * the next S-curve while the current one decelerates; 0.5 of our constant-jerk profiles' acceleration time gives
     * its corner speeds (≈3 m/s at 90° with the defaults).
     */
    static final double BLEND = 0.5;
    private final WpNav wp;
    private final RtlNav rtl;
    private final LandNav land;
    private static final String[] STATES = java.util.Arrays.stream(SubMode.values())
            .map(x -> "AUTO/" + x).toArray(String[]::new);
    private SubMode sub = SubMode.WAITING;
    private boolean started;
    private boolean fast;
    private boolean blendNext;
    private boolean completeNow;
    private double radiusM;
    private double holdS;
    private double heldS;
    private double hx, hy, hz;
    private double takeoffZ;
    private int currentSeq;

    ModeAuto(Vehicle v) {
        super(v);
        wp = new WpNav(v);
        rtl = new RtlNav(v, wp);
        land = new LandNav(v);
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
        started = false;
        sub = SubMode.WAITING;
        blendNext = false;
        return null;
    }

    @Override
    public void exit() {
        wp.stop();
        rtl.stop();
        v.withMissionSpeed(false);
        v.missionRunner().stop();
        started = false;
    }

    /** Restarts the mission at {@code seq} (MISSION_SET_CURRENT while in AUTO). */
    public void restartAt(int seq) {
        blendNext = false;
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
        Target t = v.target();
        switch (sub) {
            case TAKEOFF:
                v.flyTarget();
                t.shapeXYToPosition(hx, hy, v.wpSpeed(), v.wpAccel(), v.jerkXY(), dt);
                t.shapeZToAltitude(takeoffZ, v.climbSpeed(), v.descentSpeed(), v.accelZ(), v.jerkZ(), dt);
                if (Math.abs(t.pz - takeoffZ) < 0.02 && Math.abs(t.vz) < 0.05) {
                    reached();
                }
                break;
            case WP:
                v.flyTarget();
                wp.update(dt);
                autoYawAlongLeg();
                if (fast) {
                    if (wp.remaining() <= radiusM || wp.timeRemaining() <= BLEND * wp.accelTime()) {
                        blendNext = true;
                        reached();
                    }
                } else if (wp.finished()) {
                    hx = wp.destX();
                    hy = wp.destY();
                    hz = wp.destZ();
                    if (holdS > 0) {
                        sub = SubMode.LOITER;
                        heldS = 0;
                    } else {
                        reached();
                    }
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
                if (wp.finished()) {
                    sub = SubMode.LAND;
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

    private void hold(double dt) {
        v.flyTarget();
        Target t = v.target();
        t.shapeXYToPosition(hx, hy, v.wpSpeed(), v.wpAccel(), v.jerkXY(), dt);
        t.shapeZToAltitude(hz, v.climbSpeed(), v.descentSpeed(), v.accelZ(), v.jerkZ(), dt);
    }

    private void autoYawAlongLeg() {
        int beh = (int) v.param(Vehicle.P_WP_YAW_BEHAVIOR);
        if (beh == 0 || wp.remaining() < 2) {
            return;
        }
        double b = wp.legBearingDeg();
        if (!Double.isNaN(b)) {
            v.autoYaw(b);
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
        blendNext = false;
        wp.stop();
        sub = SubMode.DONE;
        v.missionComplete();
    }

    @Override
    public void startNav(MissionItem it) {
        currentSeq = it.seq();
        v.missionCurrentChanged(it.seq());
        Target t = v.target();
        double x = it.latE7() == 0 && it.lonE7() == 0 ? t.px : v.northOf(it.latE7());
        double y = it.latE7() == 0 && it.lonE7() == 0 ? t.py : v.eastOf(it.lonE7());
        double z = v.zOf(it.frame(), it.altM());
        boolean blend = blendNext;
        blendNext = false;
        fast = false;
        holdS = 0;
        switch (it.command()) {
            case MavCmd.NAV_TAKEOFF:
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
                    completeNow = true;
                    sub = SubMode.LOITER;
                    holdS = Double.MAX_VALUE;
                }
                break;
            case MavCmd.NAV_WAYPOINT:
            case MavCmd.NAV_SPLINE_WAYPOINT:
                holdS = Math.max(0, it.param1());
                radiusM = it.param2() > 0 ? it.param2() : v.param(Vehicle.P_WPNAV_RADIUS) / 100.0;
                MissionItem next = v.missionRunner().peekNextNav();
                fast = holdS == 0 && next != null && (next.command() == MavCmd.NAV_WAYPOINT
                        || next.command() == MavCmd.NAV_SPLINE_WAYPOINT);
                startLeg(blend, x, y, z);
                sub = SubMode.WP;
                break;
            case MavCmd.NAV_LOITER_UNLIM:
                holdS = Double.MAX_VALUE;
                startLeg(blend, x, y, z);
                sub = SubMode.WP;
                break;
            case MavCmd.NAV_LOITER_TIME:
                holdS = Math.max(0, it.param1());
                startLeg(blend, x, y, z);
                sub = SubMode.WP;
                break;
            case MavCmd.NAV_LOITER_TURNS: {
                double r = Math.max(1, Math.abs(it.param3()));
                holdS = Math.max(0, it.param1()) * 2 * Math.PI * r / Math.max(0.5, Math.min(v.wpSpeed(), 5));
                startLeg(blend, x, y, z);
                sub = SubMode.WP;
                break;
            }
            case MavCmd.NAV_DELAY:
                hx = t.px;
                hy = t.py;
                hz = t.pz;
                holdS = Math.max(0, it.param1());
                heldS = 0;
                sub = SubMode.LOITER;
                break;
            case MavCmd.NAV_RETURN_TO_LAUNCH:
                wp.stop();
                rtl.start();
                sub = SubMode.RTL;
                break;
            case MavCmd.NAV_LAND:
                if (it.latE7() != 0 || it.lonE7() != 0) {
                    wp.startFromStop(x, y, t.pz);
                    sub = SubMode.LAND_APPROACH;
                } else {
                    wp.stop();
                    land.start(t.px, t.py, true);
                    sub = SubMode.LAND;
                }
                break;
            default:
                completeNow = true;
                break;
        }
    }

    private void startLeg(boolean blend, double x, double y, double z) {
        if (blend) {
            wp.startNext(x, y, z);
        } else {
            wp.startFromStop(x, y, z);
        }
    }

    @Override
    public void runDo(MissionItem it) {
        v.runMissionDo(it);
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
