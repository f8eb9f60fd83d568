package org.ardusim.vehicle;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.ardusim.mavlink.CopterMode;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mavlink.MavFrame;
import org.ardusim.mavlink.MavLandedState;
import org.ardusim.mavlink.MavMissionResult;
import org.ardusim.mavlink.MavModeFlag;
import org.ardusim.mavlink.MavProtocolCapability;
import org.ardusim.mavlink.MavSysStatusSensor;
import org.ardusim.mavlink.MavResult;
import org.ardusim.mavlink.MavSeverity;
import org.ardusim.mavlink.MavState;
import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.messages.Attitude;
import org.ardusim.mavlink.messages.AutopilotVersion;
import org.ardusim.mavlink.messages.BatteryStatus;
import org.ardusim.mavlink.messages.CommandAck;
import org.ardusim.mavlink.messages.CommandInt;
import org.ardusim.mavlink.messages.CommandLong;
import org.ardusim.mavlink.messages.EkfStatusReport;
import org.ardusim.mavlink.messages.ExtendedSysState;
import org.ardusim.mavlink.messages.GlobalPositionInt;
import org.ardusim.mavlink.messages.GpsGlobalOrigin;
import org.ardusim.mavlink.messages.GpsRawInt;
import org.ardusim.mavlink.messages.Heartbeat;
import org.ardusim.mavlink.messages.HomePosition;
import org.ardusim.mavlink.messages.LocalPositionNed;
import org.ardusim.mavlink.messages.MessageInterval;
import org.ardusim.mavlink.messages.MissionAck;
import org.ardusim.mavlink.messages.MissionClearAll;
import org.ardusim.mavlink.messages.MissionCount;
import org.ardusim.mavlink.messages.MissionCurrent;
import org.ardusim.mavlink.messages.MissionItemInt;
import org.ardusim.mavlink.messages.MissionItemReached;
import org.ardusim.mavlink.messages.MissionRequest;
import org.ardusim.mavlink.messages.MissionRequestInt;
import org.ardusim.mavlink.messages.MissionRequestList;
import org.ardusim.mavlink.messages.MissionSetCurrent;
import org.ardusim.mavlink.messages.ParamRequestList;
import org.ardusim.mavlink.messages.ParamRequestRead;
import org.ardusim.mavlink.messages.ParamSet;
import org.ardusim.mavlink.messages.ParamValue;
import org.ardusim.mavlink.messages.RcChannels;
import org.ardusim.mavlink.messages.RcChannelsOverride;
import org.ardusim.mavlink.messages.RequestDataStream;
import org.ardusim.mavlink.messages.SetMode;
import org.ardusim.mavlink.messages.SetPositionTargetGlobalInt;
import org.ardusim.mavlink.messages.SetPositionTargetLocalNed;
import org.ardusim.mavlink.messages.Statustext;
import org.ardusim.mavlink.messages.SysStatus;
import org.ardusim.mavlink.messages.SystemTime;
import org.ardusim.mavlink.messages.Timesync;
import org.ardusim.mavlink.messages.VfrHud;
import org.ardusim.vehicle.dynamics.Multicopter;
import org.ardusim.vehicle.mission.MissionConversion;
import org.ardusim.vehicle.mission.MissionItem;
import org.ardusim.vehicle.mission.MissionRunner;
import org.ardusim.vehicle.mode.Mode;
import org.ardusim.vehicle.net.Connection;
import org.ardusim.vehicle.param.ParamDef;
import org.ardusim.vehicle.param.ParamTable;

/**
 * The vehicle's MAVLink side, run on the physics thread: commands and their COMMAND_ACK, the parameter protocol,
 * the mission protocol (both directions, int and legacy float items), stream rates and telemetry.
 */
final class GcsProtocol {
    // telemetry kinds
    static final int S_HEARTBEAT = 0, S_SYS_STATUS = 1, S_SYSTEM_TIME = 2, S_GPS_RAW_INT = 3, S_ATTITUDE = 4,
            S_GPI = 5, S_LPN = 6, S_VFR_HUD = 7, S_MISSION_CURRENT = 8, S_BATTERY_STATUS = 9, S_HOME_POSITION = 10,
            S_EKF = 11, S_EXT_SYS_STATE = 12, S_RC_CHANNELS = 13, S_AUTOPILOT_VERSION = 14, S_COUNT = 15;
    static final int[] MSG_ID = {0, 1, 2, 24, 30, 33, 32, 74, 42, 147, 242, 193, 245, 65, 148};
    private static final ParamTable PT = Vehicle.PARAMS;
    private static final int SR_EXT_STAT = PT.require("MAV1_EXT_STAT");
    private static final int SR_EXTRA1 = PT.require("MAV1_EXTRA1");
    private static final int SR_EXTRA2 = PT.require("MAV1_EXTRA2");
    private static final int SR_EXTRA3 = PT.require("MAV1_EXTRA3");
    private static final int SR_POSITION = PT.require("MAV1_POSITION");
    private static final int SR_RC_CHAN = PT.require("MAV1_RC_CHAN");
    private static final int SR_RAW_SENS = PT.require("MAV1_RAW_SENS");
    /** The MAV1_ stream-rate parameter that rates each telemetry kind, -1 for none. */
    private static final int[] GROUP = {-1, SR_EXT_STAT, SR_EXTRA3, SR_EXT_STAT, SR_EXTRA1, SR_POSITION, SR_POSITION,
        SR_EXTRA2, SR_EXT_STAT, SR_EXTRA3, -1, SR_EXTRA3, -1, SR_RC_CHAN, -1};
    private static final long NO_OVERRIDE = Long.MIN_VALUE;
    private static final float FORCE = MavCmd.ARM_DISARM_FORCE;
    /** ArduPilot's MissionItemProtocol: the request is repeated after 1 s, the upload dropped 8 s after the last item. */
    private static final double UPLOAD_REPEAT_S = 1.0;
    private static final double UPLOAD_TIMEOUT_S = 8.0;
    private static final long SW_VERSION = 0x04070000L;
    private static final byte[] GIT_HASH = "90700977".getBytes(StandardCharsets.US_ASCII);
    /**
     * SYS_STATUS sensor bits as ArduCopter SITL 4.7 reports them on the ground with sitl/copter.parm
     * (scripts/conformance): present 0x5231fc2f, enabled 0x5221fc2f (the fence is present but not enabled), healthy
     * 0x5631fc2f (ArduPilot also marks the absent proximity sensor healthy); the pre-arm bit (0x10000000) and the
     * terrain bit (while TERRAIN_ENABLE ≠ 0) are set apart.
     */
    private static final long SENSORS_PRESENT = 0x4231fc2fL;
    private static final long SENSORS_ENABLED = 0x4221fc2fL;
    private static final long SENSORS_HEALTHY = 0x4631fc2fL;

    private static final long AHRS = 0x200000L, XY_CONTROL = 0x4000L, Z_CONTROL = 0x2000L;

    /** GCS_Copter's modes with horizontal position control (they also control altitude). */
    private static boolean usesXYControl(CopterMode m) {
        return m == CopterMode.AUTO || m == CopterMode.GUIDED || m == CopterMode.LOITER || m == CopterMode.RTL
                || m == CopterMode.LAND || m == CopterMode.BRAKE;
    }

    /** MAV_VTOL_STATE_MC: what ArduCopter reports in EXTENDED_SYS_STATE. */
    private static final int MAV_VTOL_STATE_MC = 3;

    /** AUTOPILOT_VERSION capabilities of ArduCopter SITL 4.7. */
    static final long ARDUCOPTER_CAPABILITIES = 0xfbefL;

    private final Vehicle v;
    private final long[] overrideUs = new long[S_COUNT];
    private final long[] intervalTicks = new long[S_COUNT];
    private final long[] nextTick = new long[S_COUNT];
    private final int[] rcBuf = new int[8];
    private final int[] voltages = new int[10];
    private final int[] voltagesExt = new int[4];
    private boolean streamsDirty = true;
    private int pendingReached = -1;
    /** What a command sends after its COMMAND_ACK (ArduPilot queues these replies behind the ACK), or null. */
    private Runnable afterAck;

    // mission upload state (one transfer at a time, bound to the link that started it)
    private Connection upLink;
    private int upCount;
    private int upExpected;
    private int upSys, upComp;
    private final List<MissionItem> upItems = new ArrayList<>();
    private double upLastRequestS;
    private double upLastReceiveS;
    private boolean itemWarningSent;
    private boolean requestWarningSent;

    GcsProtocol(Vehicle v) {
        this.v = v;
        java.util.Arrays.fill(overrideUs, NO_OVERRIDE);
    }

    static boolean handles(int id) {
        switch (id) {
            case SetMode.ID: case ParamRequestRead.ID: case ParamRequestList.ID: case ParamSet.ID:
            case org.ardusim.mavlink.messages.MissionItem.ID: case MissionRequest.ID: case MissionSetCurrent.ID:
            case MissionRequestList.ID: case MissionCount.ID: case MissionClearAll.ID: case MissionAck.ID:
            case MissionRequestInt.ID: case RequestDataStream.ID: case RcChannelsOverride.ID: case MissionItemInt.ID:
            case CommandInt.ID: case CommandLong.ID: case SetPositionTargetLocalNed.ID:
            case SetPositionTargetGlobalInt.ID: case Timesync.ID:
                return true;
            default:
                return false;
        }
    }

    private boolean forMe(int targetSystem) {
        return targetSystem == 0 || targetSystem == v.sysId;
    }

    // ---------------------------------------------------------------- dispatch

    void handle(Connection c, MavlinkMessage m) {
        if (m instanceof CommandLong) {
            CommandLong k = (CommandLong) m;
            if (forMe(k.targetSystem())) {
                ack(c, k.command(), command(c, k.command(), MavFrame.GLOBAL_RELATIVE_ALT, k.param1(), k.param2(), k.param3(),
                        k.param4(), k.param5(), k.param6(), k.param7(), false, 0, 0));
            }
        } else if (m instanceof CommandInt) {
            CommandInt k = (CommandInt) m;
            if (forMe(k.targetSystem())) {
                ack(c, k.command(), command(c, k.command(), k.frame(), k.param1(), k.param2(), k.param3(), k.param4(),
                        k.x() / 1e7f, k.y() / 1e7f, k.z(), true, k.x(), k.y()));
            }
        } else if (m instanceof SetMode) {
            SetMode s = (SetMode) m;
            if (forMe(s.targetSystem())) {
                // as 4.7: SET_MODE is a message, not a command: no COMMAND_ACK (use MAV_CMD_DO_SET_MODE for one)
                if ((s.baseMode() & MavModeFlag.CUSTOM_MODE_ENABLED) != 0) {
                    setMode(CopterMode.of(s.customMode()), s.customMode());
                }
            }
        } else if (m instanceof RcChannelsOverride) {
            RcChannelsOverride o = (RcChannelsOverride) m;
            if (forMe(o.targetSystem())) {
                rcBuf[0] = o.chan1Raw();
                rcBuf[1] = o.chan2Raw();
                rcBuf[2] = o.chan3Raw();
                rcBuf[3] = o.chan4Raw();
                rcBuf[4] = o.chan5Raw();
                rcBuf[5] = o.chan6Raw();
                rcBuf[6] = o.chan7Raw();
                rcBuf[7] = o.chan8Raw();
                v.rcOverride(rcBuf);
            }
        } else if (m instanceof SetPositionTargetGlobalInt) {
            SetPositionTargetGlobalInt p = (SetPositionTargetGlobalInt) m;
            if (forMe(p.targetSystem())) {
                positionTargetGlobal(p);
            }
        } else if (m instanceof SetPositionTargetLocalNed) {
            SetPositionTargetLocalNed p = (SetPositionTargetLocalNed) m;
            if (forMe(p.targetSystem())) {
                positionTargetLocal(p);
            }
        } else if (m instanceof ParamRequestList) {
            if (forMe(((ParamRequestList) m).targetSystem())) {
                banner(c); // as ArduPilot: "requesting parameters is a convenient way to get extra information"
                c.paramCursor = 0;
            }
        } else if (m instanceof ParamRequestRead) {
            ParamRequestRead r = (ParamRequestRead) m;
            if (forMe(r.targetSystem())) {
                int i = r.paramIndex() >= 0 ? r.paramIndex() : PT.indexOf(r.paramId());
                if (i >= 0 && i < PT.size()) {
                    // as GCS_Param.cpp: a read by name answers with index -1 (65535 on the wire)
                    c.send(paramValue(i, r.paramIndex() >= 0 ? i : PARAM_INDEX_NONE));
                }
            }
        } else if (m instanceof ParamSet) {
            ParamSet s = (ParamSet) m;
            if (forMe(s.targetSystem())) {
                paramSet(s.paramId(), s.paramValue());
            }
        } else if (m instanceof RequestDataStream) {
            RequestDataStream r = (RequestDataStream) m;
            if (forMe(r.targetSystem())) {
                requestDataStream(r.reqStreamId(), r.startStop() == 0 ? 0 : r.reqMessageRate());
            }
        } else if (m instanceof Timesync) {
            Timesync t = (Timesync) m;
            if (t.tc1() == 0) {
                c.send(new Timesync(v.timeBootMs() * 1_000_000L, t.ts1(), c.peerSys(), c.peerComp()));
            }
        } else {
            missionMessage(c, m);
        }
    }

    private void ack(Connection c, int command, int result) {
        if (result >= 0) {
            c.send(new CommandAck(command, result, 0, 0, c.peerSys(), c.peerComp()));
        }
        Runnable then = afterAck;
        afterAck = null;
        if (then != null) {
            then.run();
        }
    }

    // ---------------------------------------------------------------- commands

    private int command(Connection c, int cmd, int frame, float p1, float p2, float p3, float p4, float p5, float p6,
                        float p7, boolean isInt, int xE7, int yE7) {
        switch (cmd) {
            case MavCmd.COMPONENT_ARM_DISARM: {
                boolean force = p2 == FORCE;
                if (p1 == 1) {
                    String r = v.arm(force);
                    if (r != null) {
                        v.statustext(MavSeverity.CRITICAL, r);
                        return MavResult.FAILED;
                    }
                    return MavResult.ACCEPTED;
                }
                if (p1 == 0) {
                    if (!v.armed()) {
                        return MavResult.ACCEPTED;
                    }
                    if (!v.landed() && !force) {
                        v.statustext(MavSeverity.CRITICAL, "Disarm: vehicle is flying (use force)");
                        return MavResult.FAILED;
                    }
                    v.disarm("GCS");
                    return MavResult.ACCEPTED;
                }
                return MavResult.DENIED;
            }
            case MavCmd.DO_SET_MODE:
                if (((int) p1 & MavModeFlag.CUSTOM_MODE_ENABLED) == 0) {
                    return MavResult.UNSUPPORTED;
                }
                return setMode(CopterMode.of((long) p2), (long) p2);
            case MavCmd.NAV_TAKEOFF:
                // ArduCopter: COMMAND_INT must use a relative frame; FAILED (no text) when the mode refuses
                if (isInt && frame != MavFrame.GLOBAL_RELATIVE_ALT && frame != MavFrame.GLOBAL_RELATIVE_ALT_INT) {
                    return MavResult.DENIED;
                }
                return v.modes().current().doUserTakeoff(p7, p3 == 0) ? MavResult.ACCEPTED : MavResult.FAILED;
            case MavCmd.NAV_LAND:
                return setMode(CopterMode.LAND, CopterMode.LAND.number());
            case MavCmd.NAV_RETURN_TO_LAUNCH:
                return setMode(CopterMode.RTL, CopterMode.RTL.number());
            case MavCmd.MISSION_START:
                // as ArduCopter: a first or last item is not supported (DENIED); AUTO resumes or starts the mission
                if (p1 != 0 || p2 != 0) {
                    return MavResult.DENIED;
                }
                return setMode(CopterMode.AUTO, CopterMode.AUTO.number());
            case MavCmd.DO_SET_MISSION_CURRENT:
                return setMissionCurrent(c, p1, p2 == 1);
            case MavCmd.RUN_PREARM_CHECKS:
                return runPreArmChecks();
            case MavCmd.DO_REPOSITION: {
                // as ArduCopter: outside a guided-type mode only with the change-mode flag, then GUIDED first
                if (!v.modes().current().inGuidedMode()) {
                    if (((int) p2 & 1) == 0) {
                        return MavResult.DENIED;
                    }
                    if (setMode(CopterMode.GUIDED, CopterMode.GUIDED.number()) != MavResult.ACCEPTED) {
                        return MavResult.FAILED;
                    }
                }
                Mode g = v.modes().current();
                int lat = isInt ? xE7 : Math.round(p5 * 1e7f);
                int lon = isInt ? yE7 : Math.round(p6 * 1e7f);
                double x = lat == 0 && lon == 0 ? v.target().px : v.northOf(lat);
                double y = lat == 0 && lon == 0 ? v.target().py : v.eastOf(lon);
                double z = Float.isNaN(p7) ? v.target().pz : v.zOf(frame, p7);
                if (p1 > 0) {
                    g.setSpeedXY(p1);
                }
                return g.setDestination(x, y, z) ? MavResult.ACCEPTED : MavResult.FAILED;
            }
            case MavCmd.DO_CHANGE_SPEED:
                return changeSpeed(p1, p2);
            case MavCmd.CONDITION_YAW:
                // as ArduCopter: any mode takes it (only the modes with automatic yaw turn); FAILED for bad angles
                if (!(p1 >= 0 && p1 <= 360) || (p4 != 0 && p4 != 1)) {
                    return MavResult.FAILED;
                }
                v.conditionYaw(p1, p2, (int) p3, p4 == 1);
                return MavResult.ACCEPTED;
            case MavCmd.DO_SET_HOME: {
                int lat = isInt ? xE7 : Math.round(p5 * 1e7f);
                int lon = isInt ? yE7 : Math.round(p6 * 1e7f);
                return v.setHome(p1 == 1, lat, lon, v.zOf(isInt ? frame : MavFrame.GLOBAL, p7))
                        ? MavResult.ACCEPTED : MavResult.FAILED;
            }
            case MavCmd.SET_MESSAGE_INTERVAL: {
                int k = kindOf((int) p1);
                if (k < 0) {
                    return MavResult.UNSUPPORTED;
                }
                overrideUs[k] = p2 == 0 ? NO_OVERRIDE : (long) p2;
                streamsDirty = true;
                return MavResult.ACCEPTED;
            }
            case MavCmd.GET_MESSAGE_INTERVAL: {
                int k = kindOf((int) p1);
                if (k < 0) {
                    c.send(new MessageInterval((int) p1, 0));
                    return MavResult.ACCEPTED;
                }
                recomputeStreams();
                long us = intervalTicks[k] <= 0 ? -1 : Math.round(intervalTicks[k] * v.dt() * 1e6);
                c.send(new MessageInterval((int) p1, (int) us));
                return MavResult.ACCEPTED;
            }
            case MavCmd.REQUEST_MESSAGE: {
                if ((int) p1 == GpsGlobalOrigin.ID) {
                    // as ArduPilot: accepted, sent only once the EKF origin is set
                    if (v.gpsLock()) {
                        c.send(origin());
                    }
                    return MavResult.ACCEPTED;
                }
                int k = kindOf((int) p1);
                if (k < 0) {
                    return MavResult.FAILED; // as ArduPilot for a message id it has no sender for
                }
                if (known(k)) {
                    c.send(build(k));
                }
                return MavResult.ACCEPTED;
            }
            case MAV_CMD_DO_SEND_BANNER:
                banner(c);
                return MavResult.ACCEPTED;
            case MavCmd.REQUEST_AUTOPILOT_CAPABILITIES:
                c.send(build(S_AUTOPILOT_VERSION));
                return MavResult.ACCEPTED;
            case MavCmd.GET_HOME_POSITION:
                if (!v.homeSet()) {
                    return MavResult.FAILED;
                }
                c.send(build(S_HOME_POSITION));
                return MavResult.ACCEPTED;
            default:
                return MavResult.UNSUPPORTED;
        }
    }

    private int setMode(CopterMode mode, long number) {
        if (mode == null) {
            v.statustext(MavSeverity.WARNING, "No such mode " + number); // ArduPilot's notify_no_such_mode
            return MavResult.FAILED;
        }
        if (!v.modes().supports(mode)) {
            v.statustext(MavSeverity.WARNING, "Mode change to " + mode.name() + " failed: not supported by the embedded vehicle");
            return MavResult.FAILED;
        }
        return v.setMode(mode) == null ? MavResult.ACCEPTED : MavResult.FAILED;
    }

    /**
     * MAV_CMD_DO_SET_MISSION_CURRENT as GCS_Common's handler: DENIED for an item that does not exist, FAILED with no
     * mission; else the item becomes current (0 restarts at 1; a mission that is not running stops there, so AUTO
     * resumes at it; in AUTO the vehicle flies to it at once) and MISSION_CURRENT follows the ACK with the current
     * navigation item. With {@code reset} (param2 = 1) the mission is reset (jump counters) and resumed: it runs from
     * that item (mission_state ACTIVE) even outside AUTO, as AP_Mission's resume does.
     */
    private int setMissionCurrent(Connection c, float seqF, boolean reset) {
        MissionRunner r = v.missionRunner();
        int seq = (int) seqF;
        if (!(seqF >= 0) || seq >= v.mission().size()) {
            return MavResult.DENIED;
        }
        if (reset) {
            r.reset();
        }
        boolean resumeHere = reset && (v.modes().current().id() != CopterMode.AUTO || !v.armed());
        if (!setCurrent(seq, !resumeHere)) {
            return MavResult.FAILED;
        }
        if (resumeHere) {
            r.startFrom(r.resumeFrom(), announcer); // AP_Mission's resume outside a running AUTO: started, not flown
        }
        afterAck = () -> c.send(missionCurrent(r.reported()));
        return MavResult.ACCEPTED;
    }

    /**
     * AP_Mission's {@code set_current_cmd} with the mode told: a running mission (AUTO) flies to the item at once, and
     * completes when there is no navigation item from there (false then, as for an item that is not there).
     */
    private boolean setCurrent(int seq, boolean tellMode) {
        boolean running = v.missionRunner().state() == MissionRunner.State.RUNNING;
        boolean ok = v.missionRunner().setCurrent(seq);
        if (tellMode && (ok || running)) {
            v.modes().current().missionCurrentChanged(Math.max(1, seq));
        }
        return ok;
    }

    /** Starts mission items without flying them: only AP_Mission's "Mission: N Type" texts. */
    private final MissionRunner.Executor announcer = new MissionRunner.Executor() {
        @Override
        public void startNav(MissionItem item) {
            v.missionCurrentChanged(item.seq());
        }

        @Override
        public void runDo(MissionItem item) {
            missionCommandStarted(item);
        }
    };

    /**
     * MAV_CMD_RUN_PREARM_CHECKS as GCS_Common's handler: TEMPORARILY_REJECTED while armed; else ACCEPTED, and then
     * (after the ACK, as ArduPilot's queued texts) a "PreArm: ..." STATUSTEXT for the failing check, none when they pass.
     */
    private int runPreArmChecks() {
        if (v.armed()) {
            return MavResult.TEMPORARILY_REJECTED;
        }
        String failure = v.param(Vehicle.P_ARMING_CHECK) != 0 ? v.preArmFailure() : null;
        if (failure != null) {
            afterAck = () -> v.statustext(MavSeverity.CRITICAL, "PreArm: " + failure);
        }
        return MavResult.ACCEPTED;
    }

    /** MAV_CMD_DO_CHANGE_SPEED as ArduCopter: a speed above 0, type 0/1 horizontal, 2 climb, 3 descent. */
    private int changeSpeed(float type, float speedMps) {
        if (!(speedMps > 0) || type < 0 || type > 3) {
            return MavResult.DENIED;
        }
        Mode m = v.modes().current();
        boolean ok = type == 2 ? m.setSpeedUp(speedMps) : type == 3 ? m.setSpeedDown(speedMps) : m.setSpeedXY(speedMps);
        return ok ? MavResult.ACCEPTED : MavResult.FAILED;
    }

    private static final int POS_IGNORE = 0b111;
    private static final int VEL_IGNORE = 0b111000;
    private static final int YAW_IGNORE = 1 << 10;

    private void positionTargetGlobal(SetPositionTargetGlobalInt p) {
        Mode g = v.modes().current();
        if (!g.inGuidedMode()) {
            return;
        }
        int mask = p.typeMask();
        if ((mask & POS_IGNORE) == 0) {
            double x = v.northOf(p.latInt());
            double y = v.eastOf(p.lonInt());
            double z = v.zOf(p.coordinateFrame(), p.alt());
            g.setDestination(x, y, z);
        } else if ((mask & VEL_IGNORE) == 0) {
            g.setVelocity(p.vx(), p.vy(), -p.vz());
        }
        if ((mask & YAW_IGNORE) == 0) {
            v.conditionYaw(Math.toDegrees(p.yaw()), 0, 0, false); // an absolute heading, the shorter way
        }
    }

    private void positionTargetLocal(SetPositionTargetLocalNed p) {
        Mode g = v.modes().current();
        if (!g.inGuidedMode()) {
            return;
        }
        int mask = p.typeMask();
        int f = p.coordinateFrame();
        Multicopter b = v.body();
        double h = Math.toRadians(b.yawDeg);
        boolean body = f == MavFrame.BODY_NED || f == MavFrame.BODY_OFFSET_NED || f == MavFrame.BODY_FRD;
        double rx = body ? p.x() * Math.cos(h) - p.y() * Math.sin(h) : p.x();
        double ry = body ? p.x() * Math.sin(h) + p.y() * Math.cos(h) : p.y();
        if ((mask & POS_IGNORE) == 0) {
            boolean offset = f == MavFrame.LOCAL_OFFSET_NED || body;
            double x = offset ? b.x + rx : rx;
            double y = offset ? b.y + ry : ry;
            double z = offset ? b.z - p.z() : -p.z();
            g.setDestination(x, y, z);
        } else if ((mask & VEL_IGNORE) == 0) {
            double vx = body ? p.vx() * Math.cos(h) - p.vy() * Math.sin(h) : p.vx();
            double vy = body ? p.vx() * Math.sin(h) + p.vy() * Math.cos(h) : p.vy();
            g.setVelocity(vx, vy, -p.vz());
        }
        if ((mask & YAW_IGNORE) == 0) {
            v.conditionYaw(Math.toDegrees(p.yaw()), 0, 0, false); // an absolute heading, the shorter way
        }
    }

    // ---------------------------------------------------------------- parameters

    /** The param_index of a PARAM_VALUE that answers a name or a PARAM_SET (ArduPilot sends -1 as uint16). */
    static final int PARAM_INDEX_NONE = 65535;

    /** PARAM_VALUE of parameter i, reported with {@code index} ({@link #PARAM_INDEX_NONE} for answers to a name). */
    ParamValue paramValue(int i, int index) {
        ParamDef d = PT.def(i);
        return new ParamValue(d.name(), v.params[i], d.type(), PT.size(), index);
    }

    private void paramSet(String name, float value) {
        int i = PT.indexOf(name);
        if (i < 0 || Float.isNaN(value) || Float.isInfinite(value)) {
            return; // as ArduPilot: an unknown name, NaN or infinity is ignored without an answer
        }
        ParamDef d = PT.def(i);
        float val = value;
        if (d.type() != 9 && d.type() != 10) {
            val = Math.round(val);
        }
        if (d.effective() && !d.accepts(val)) {
            v.statustext(MavSeverity.WARNING, String.format(Locale.ROOT, "Param %s: %s out of range %s..%s, kept %s",
                    d.name(), fmt(value), fmt(d.min()), fmt(d.max()), fmt(v.params[i])));
        } else if (!Float.isNaN(val) && !Float.isInfinite(val)) {
            v.params[i] = val;
            if (d.name().startsWith("MAV1_")) {
                streamsDirty = true;
            }
        }
        ParamValue pv = paramValue(i, PARAM_INDEX_NONE);
        for (int k = 0; k < v.links.size(); k++) {
            v.links.get(k).send(pv);
        }
    }

    private static String fmt(float f) {
        return f == Math.rint(f) && Math.abs(f) < 1e9 ? Long.toString((long) f) : Float.toString(f);
    }

    private void requestDataStream(int stream, int rateHz) {
        int r = Math.max(0, Math.min(50, rateHz));
        switch (stream) {
            case 0:
                for (int p : new int[] {SR_EXT_STAT, SR_EXTRA1, SR_EXTRA2, SR_EXTRA3, SR_POSITION, SR_RC_CHAN, SR_RAW_SENS}) {
                    v.params[p] = r;
                }
                break;
            case 1: v.params[SR_RAW_SENS] = r; break;
            case 2: v.params[SR_EXT_STAT] = r; break;
            case 3: v.params[SR_RC_CHAN] = r; break;
            case 6: v.params[SR_POSITION] = r; break;
            case 10: v.params[SR_EXTRA1] = r; break;
            case 11: v.params[SR_EXTRA2] = r; break;
            case 12: v.params[SR_EXTRA3] = r; break;
            default: return;
        }
        streamsDirty = true;
    }

    // ---------------------------------------------------------------- streams and telemetry

    private static int kindOf(int msgId) {
        for (int k = 0; k < S_COUNT; k++) {
            if (MSG_ID[k] == msgId) {
                return k;
            }
        }
        return -1;
    }

    private void recomputeStreams() {
        if (!streamsDirty) {
            return;
        }
        streamsDirty = false;
        double dt = v.dt();
        for (int k = 0; k < S_COUNT; k++) {
            long ticks;
            long o = overrideUs[k];
            if (o != NO_OVERRIDE) {
                ticks = o < 0 ? 0 : Math.max(1, Math.round(o / 1e6 / dt));
            } else if (k == S_HEARTBEAT) {
                ticks = Math.round(1.0 / dt);
            } else if (GROUP[k] >= 0 && v.params[GROUP[k]] > 0) {
                ticks = Math.max(1, Math.round(1.0 / v.params[GROUP[k]] / dt));
            } else {
                ticks = 0;
            }
            if (ticks != intervalTicks[k]) {
                intervalTicks[k] = ticks;
                // stagger vehicles so that a fleet's telemetry is spread over the steps
                nextTick[k] = v.tick() + (ticks > 0 ? (v.index * 7L + k) % ticks : 0);
            }
        }
    }

    void afterStep(long tick) {
        if (pendingReached >= 0) {
            broadcast(new MissionItemReached(pendingReached));
            pendingReached = -1;
        }
        recomputeStreams();
        List<Connection> links = v.links;
        if (!links.isEmpty()) {
            for (int k = 0; k < S_COUNT; k++) {
                long iv = intervalTicks[k];
                if (iv > 0 && tick >= nextTick[k]) {
                    nextTick[k] = tick + iv;
                    if (!known(k)) {
                        continue;
                    }
                    MavlinkMessage m = build(k);
                    for (int i = 0; i < links.size(); i++) {
                        links.get(i).send(m);
                    }
                }
            }
            for (int i = 0; i < links.size(); i++) {
                Connection c = links.get(i);
                int sent = 0;
                while (c.paramCursor >= 0 && sent < 40 && c.free() > 8 * 1024) {
                    c.send(paramValue(c.paramCursor, c.paramCursor));
                    sent++;
                    if (++c.paramCursor >= PT.size()) {
                        c.paramCursor = -1;
                    }
                }
            }
        }
        missionUploadTimeout();
        // as ArduPilot, a TIMESYNC request now and then (every 10 s, staggered) even when nothing was asked for
        long every = Math.max(1, Math.round(TIMESYNC_PERIOD_S / v.dt()));
        if (!links.isEmpty() && (tick + v.index * 13L) % every == 0) {
            broadcast(new Timesync(0, v.timeBootMs() * 1_000_000L, 0, 0));
        }
    }

    private static final double TIMESYNC_PERIOD_S = 10;

    void heartbeatNow() {
        broadcast(build(S_HEARTBEAT));
    }

    /** MAV_CMD_DO_SEND_BANNER. */
    private static final int MAV_CMD_DO_SEND_BANNER = 42428;

    /** ArduCopter's banner (firmware, the board's system id, frame) to one link. */
    void banner(Connection c) {
        List<String> b = ArduCopterTexts.BANNER;
        c.send(new Statustext(MavSeverity.INFO, b.get(0), 0, 0));
        // SITL sends a 32-digit hexadecimal board id; ours is made from the vehicle's index, stable over runs
        c.send(new Statustext(MavSeverity.INFO, String.format(Locale.ROOT, "%032x", 0x4152445553494dL * 1000 + v.index),
                0, 0));
        for (int i = 1; i < b.size(); i++) {
            c.send(new Statustext(MavSeverity.INFO, b.get(i), 0, 0));
        }
    }

    /** The EKF origin is set (readiness): GPS_GLOBAL_ORIGIN to every link, as ArduPilot sends it once. */
    void originSet() {
        broadcast(origin());
    }

    private GpsGlobalOrigin origin() {
        return new GpsGlobalOrigin((int) Math.round(v.latDeg(0) * 1e7), (int) Math.round(v.lonDeg(0) * 1e7),
                (int) Math.round(v.originAltM() * 1000), v.timeBootMs() * 1000);
    }

    void homeChanged() {
        if (v.homeSet()) {
            broadcast(build(S_HOME_POSITION));
        }
    }

    /** The land detector changed its mind: nothing is sent (4.7 streams EXTENDED_SYS_STATE only when asked). */
    void landedStateChanged() {
    }

    void statustext(int severity, String text) {
        String t = text.length() > 50 ? text.substring(0, 50) : text;
        broadcast(new Statustext(severity, t, 0, 0));
    }

    /**
     * A mission item completed. As ArduPilot, MISSION_ITEM_REACHED is queued, not sent at once: when two items
     * complete in one step (a waypoint and the DO command that starts with the next leg), only the last one is sent.
     * The text `Reached command #n` is ArduCopter's for waypoints, spline waypoints and LOITER_TIME only.
     */
    void missionItemReached(int seq, int command) {
        pendingReached = seq;
        if (command == MavCmd.NAV_WAYPOINT || command == MavCmd.NAV_SPLINE_WAYPOINT
                || command == MavCmd.NAV_LOITER_TIME) {
            statustext(MavSeverity.INFO, "Reached command #" + seq);
        }
    }

    /** AP_Mission's start_command text. */
    void missionCommandStarted(MissionItem it) {
        statustext(MavSeverity.INFO, "Mission: " + it.seq() + " " + ArduCopterTexts.commandType(it.command()));
    }

    /** The current item changed: nothing is sent at once (ArduPilot streams MISSION_CURRENT in EXTENDED_STATUS). */
    void missionCurrentChanged(int seq) {
    }

    private void broadcast(MavlinkMessage m) {
        for (int i = 0; i < v.links.size(); i++) {
            v.links.get(i).send(m);
        }
    }

    /**
     * Whether message kind {@code k} has something to say, as ArduPilot's senders: HOME_POSITION once a home exists,
     * LOCAL_POSITION_NED once the EKF has an origin; the others always.
     */
    private boolean known(int k) {
        return k == S_HOME_POSITION ? v.homeSet() : k != S_LPN || v.hasPosition();
    }

    MavlinkMessage build(int k) {
        Multicopter b = v.body();
        switch (k) {
            case S_HEARTBEAT: {
                // as ArduCopter's base_mode(): GUIDED_ENABLED while the position controller runs, never AUTO_ENABLED
                Mode m = v.modes().current();
                int base = MavModeFlag.CUSTOM_MODE_ENABLED | MavModeFlag.STABILIZE_ENABLED | MavModeFlag.MANUAL_INPUT_ENABLED;
                if (m.runsPositionController() || v.bootStage() == BootSequence.Stage.BOOT) {
                    base |= MavModeFlag.GUIDED_ENABLED; // also while booting, as SITL's first heartbeats
                }
                if (v.armed()) {
                    base |= MavModeFlag.SAFETY_ARMED;
                }
                // vehicle_system_status(): CRITICAL in a failsafe, STANDBY while landed, ACTIVE in the air
                int status = v.bootStage() == BootSequence.Stage.BOOT ? MavState.BOOT
                        : v.rcFailsafe() || v.battFailsafe() ? MavState.CRITICAL
                        : v.landed() ? MavState.STANDBY : MavState.ACTIVE;
                return new Heartbeat(2, 3, base, m.id().number(), status, 3);
            }
            case S_SYS_STATUS: {
                long terrain = v.param(Vehicle.P_TERRAIN_ENABLE) != 0 ? MavSysStatusSensor.TERRAIN : 0;
                long present = SENSORS_PRESENT | MavSysStatusSensor.PREARM_CHECK | terrain;
                long enabled = SENSORS_ENABLED | terrain;
                long health = SENSORS_HEALTHY | terrain;
                if (!v.gpsLock()) {
                    health &= ~(0x20L | AHRS); // GPS and AHRS unhealthy until the EKF uses GPS, as SITL
                }
                // the position and altitude controllers are enabled and healthy in the modes that use them
                CopterMode mode = v.modes().current().id();
                if (!usesXYControl(mode)) {
                    enabled &= ~XY_CONTROL;
                    health &= ~XY_CONTROL;
                }
                if (!usesXYControl(mode) && mode != CopterMode.ALT_HOLD) {
                    enabled &= ~Z_CONTROL;
                    health &= ~Z_CONTROL;
                }
                if (v.rcFailsafe()) {
                    health &= ~0x10000L;
                }
                // GCS.cpp: the pre-arm bit is enabled when arming checks are, healthy when armed or they pass
                if (v.param(Vehicle.P_ARMING_CHECK) != 0) {
                    enabled |= MavSysStatusSensor.PREARM_CHECK;
                    if (v.armed() || v.preArmChecksPassed()) {
                        health |= MavSysStatusSensor.PREARM_CHECK;
                    }
                }
                return new SysStatus(present, enabled, health, 150, (int) Math.round(v.battery().voltageV() * 1000),
                        (int) Math.round(v.battery().currentA() * 100), v.battery().remainingPercent(v.capacityMah()),
                        0, 0, 0, 0, 0, 0, 0, 0, 0);
            }
            case S_SYSTEM_TIME:
                return new SystemTime(0, v.timeBootMs());
            case S_GPS_RAW_INT: {
                // SITL's simulated GPS: no fix until it is detected, then RTK fixed (6); figures are SITL's constants
                int fix = v.bootStage().gpsFixType;
                boolean lock = fix > 0;
                return new GpsRawInt(v.timeBootMs() * 1000, fix, lock ? latE7(b) : 0, lock ? lonE7(b) : 0,
                        lock ? (int) Math.round((v.originAltM() + b.z) * 1000) : 0, lock ? 121 : 9999, lock ? 200 : 9999,
                        (int) Math.round(b.groundSpeed() * 100), cogCdeg(b), lock ? 10 : 0,
                        (int) Math.round((v.originAltM() + b.z) * 1000), lock ? 300 : 99999, lock ? 500 : 99999, 40, 0, 0);
            }
            case S_ATTITUDE: {
                double yaw = Math.toRadians(b.yawDeg);
                if (yaw > Math.PI) {
                    yaw -= 2 * Math.PI;
                }
                return new Attitude(v.timeBootMs(), (float) b.rollRad(), (float) b.pitchRad(), (float) yaw, 0, 0,
                        (float) Math.toRadians(b.yawRateDegS));
            }
            case S_GPI: {
                // as ArduPilot: latitude, longitude and altitude stay 0 until the EKF has an origin
                boolean located = v.hasPosition();
                return new GlobalPositionInt(v.timeBootMs(), located ? latE7(b) : 0, located ? lonE7(b) : 0,
                        located ? (int) Math.round((v.originAltM() + b.z) * 1000) : 0,
                        (int) Math.round((b.z - v.homeZ()) * 1000),
                        (int) Math.round(b.vx * 100), (int) Math.round(b.vy * 100), (int) Math.round(-b.vz * 100),
                        (int) Math.round(b.yawDeg * 100) % 36000);
            }
            case S_LPN:
                return new LocalPositionNed(v.timeBootMs(), (float) b.x, (float) b.y, (float) -b.z, (float) b.vx,
                        (float) b.vy, (float) -b.vz);
            case S_VFR_HUD: {
                double ax = b.vx - v.wind().wx;
                double ay = b.vy - v.wind().wy;
                int thr = v.armed() ? (int) Math.round(Math.min(100, b.thrustOverWeight() * 50)) : 0;
                return new VfrHud((float) Math.hypot(ax, ay), (float) b.groundSpeed(), (int) Math.round(b.yawDeg) % 360,
                        thr, (float) (v.originAltM() + b.z), (float) b.vz);
            }
            case S_MISSION_CURRENT:
                return missionCurrent(v.missionRunner().reported());
            case S_BATTERY_STATUS: {
                java.util.Arrays.fill(voltages, 65535);
                voltages[0] = (int) Math.round(v.battery().voltageV() * 1000);
                return new BatteryStatus(0, 0, 1, 32767, voltages.clone(), (int) Math.round(v.battery().currentA() * 100),
                        (int) Math.round(v.battery().consumedMah()), (int) Math.round(v.battery().energyWh() * 36),
                        v.battery().remainingPercent(v.capacityMah()), 0, v.battFailsafe() ? 2 : 1, voltagesExt.clone(), 0, 0);
            }
            case S_HOME_POSITION: {
                MissionItem h = v.homeItem();
                return new HomePosition(h.latE7(), h.lonE7(), Math.round(h.altM() * 1000), (float) v.homeX(),
                        (float) v.homeY(), (float) -v.homeZ(), new float[] {1, 0, 0, 0}, 0, 0, 0, v.timeBootMs() * 1000);
            }
            case S_EKF: {
                int flags = v.bootStage().ekfFlags;
                return new EkfStatusReport(flags, 0.02f, 0.01f, 0.01f, 0.02f, 0, 0);
            }
            case S_EXT_SYS_STATE: {
                // ArduCopter's landed_state(): the land detector first, then the mode's landing and take-off
                Mode m = v.modes().current();
                int ls = v.landed() ? MavLandedState.ON_GROUND : m.isLanding() ? MavLandedState.LANDING
                        : m.isTakingOff() ? MavLandedState.TAKEOFF : MavLandedState.IN_AIR;
                return new ExtendedSysState(MAV_VTOL_STATE_MC, ls);
            }
            case S_RC_CHANNELS: {
                v.rcChannels(rcBuf);
                return new RcChannels(v.timeBootMs(), 8, rcBuf[0], rcBuf[1], rcBuf[2], rcBuf[3], rcBuf[4], rcBuf[5],
                        rcBuf[6], rcBuf[7], 65535, 65535, 65535, 65535, 65535, 65535, 65535, 65535, 65535, 65535, 255);
            }
            case S_AUTOPILOT_VERSION:
            default: {
                // exactly ArduCopter SITL 4.7's bits (0xfbef): MISSION_FLOAT, PARAM_FLOAT, MISSION_INT, COMMAND_INT,
                // FTP, SET_ATTITUDE_TARGET, SET_POSITION_TARGET_LOCAL_NED/GLOBAL_INT, TERRAIN, FLIGHT_TERMINATION,
                // COMPASS_CALIBRATION, MAVLINK2, MISSION_FENCE, MISSION_RALLY (see docs/vehicle.md for what is served);
                // TERRAIN only while TERRAIN_ENABLE ≠ 0 (0 in sitl/copter.parm and here: 0xf9ef)
                long caps = ARDUCOPTER_CAPABILITIES;
                if (v.param(Vehicle.P_TERRAIN_ENABLE) == 0) {
                    caps &= ~MavProtocolCapability.TERRAIN;
                }
                return new AutopilotVersion(caps, SW_VERSION, 0, 0, 0, GIT_HASH.clone(), new byte[8], new byte[8],
                        0, 0, v.sysId, new byte[18]);
            }
        }
    }

    /** MISSION_CURRENT as ArduPilot's send_mission_current: mission_state from AP_Mission's state. */
    private MissionCurrent missionCurrent(int seq) {
        int total = Math.max(0, v.mission().size() - 1);
        int state;
        if (total == 0) {
            state = MISSION_STATE_NO_MISSION;
        } else {
            switch (v.missionRunner().state()) {
                case RUNNING: state = MISSION_STATE_ACTIVE; break;
                case COMPLETE: state = MISSION_STATE_COMPLETE; break;
                default: state = MISSION_STATE_NOT_STARTED; break;
            }
        }
        return new MissionCurrent(seq, total, state, v.modes().current().id() == CopterMode.AUTO ? 1 : 0);
    }

    private static final int MISSION_STATE_NO_MISSION = 1, MISSION_STATE_NOT_STARTED = 2, MISSION_STATE_ACTIVE = 3,
            MISSION_STATE_COMPLETE = 5;

    private int latE7(Multicopter b) {
        return (int) Math.round(v.latDeg(b.x) * 1e7);
    }

    private int lonE7(Multicopter b) {
        return (int) Math.round(v.lonDeg(b.y) * 1e7);
    }

    private static int cogCdeg(Multicopter b) {
        if (b.groundSpeed() < 0.2) {
            return 65535;
        }
        return (int) Math.round((Math.toDegrees(Math.atan2(b.vy, b.vx)) + 360) % 360 * 100) % 36000;
    }

    // ---------------------------------------------------------------- missions

    private void missionMessage(Connection c, MavlinkMessage m) {
        if (m instanceof MissionCount) {
            MissionCount mc = (MissionCount) m;
            if (!forMe(mc.targetSystem())) {
                return;
            }
            if (mc.missionType() != 0) {
                c.send(new MissionAck(c.peerSys(), c.peerComp(), MavMissionResult.UNSUPPORTED, mc.missionType()));
                return;
            }
            if (upLink != null) {
                // an upload is in progress: its own GCS may restart it, another one is refused
                if (c.peerSys() != upSys || c.peerComp() != upComp) {
                    c.send(new MissionAck(c.peerSys(), c.peerComp(), MavMissionResult.DENIED, 0));
                    return;
                }
                upLink = null;
            }
            if (mc.count() == 0) {
                v.installMission(List.of(v.homeItem()));
                c.send(new Statustext(MavSeverity.INFO, "Flight plan received", 0, 0));
                c.send(new MissionAck(c.peerSys(), c.peerComp(), MavMissionResult.ACCEPTED, 0));
                return;
            }
            upLink = c;
            upSys = c.peerSys();
            upComp = c.peerComp();
            upCount = mc.count();
            upExpected = 0;
            upItems.clear();
            upLastReceiveS = v.timeS();
            itemWarningSent = false;
            requestWarningSent = false;
            requestItem();
        } else if (m instanceof MissionItemInt) {
            MissionItemInt it = (MissionItemInt) m;
            if (!forMe(it.targetSystem())) {
                return;
            }
            if (it.current() == 2 || it.current() == 3) {
                guidedItem(c, it.current(), it.frame(), it.x(), it.y(), it.z());
                return;
            }
            receiveItem(c, it.seq(), it.missionType(), new MissionItem(it.seq(), it.frame(), it.command(),
                    it.autocontinue(), it.param1(), it.param2(), it.param3(), it.param4(), it.x(), it.y(), it.z()), true);
        } else if (m instanceof org.ardusim.mavlink.messages.MissionItem) {
            org.ardusim.mavlink.messages.MissionItem it = (org.ardusim.mavlink.messages.MissionItem) m;
            if (!forMe(it.targetSystem())) {
                return;
            }
            int lat = (int) Math.round(it.x() * 1e7);
            int lon = (int) Math.round(it.y() * 1e7);
            if (it.current() == 2 || it.current() == 3) {
                guidedItem(c, it.current(), it.frame(), lat, lon, it.z());
                return;
            }
            receiveItem(c, it.seq(), it.missionType(), new MissionItem(it.seq(), it.frame(), it.command(),
                    it.autocontinue(), it.param1(), it.param2(), it.param3(), it.param4(), lat, lon, it.z()), false);
        } else if (m instanceof MissionRequestList) {
            MissionRequestList r = (MissionRequestList) m;
            if (forMe(r.targetSystem())) {
                c.send(new MissionCount(c.peerSys(), c.peerComp(), r.missionType() == 0 ? v.mission().size() : 0, r.missionType()));
            }
        } else if (m instanceof MissionRequestInt) {
            MissionRequestInt r = (MissionRequestInt) m;
            if (forMe(r.targetSystem())) {
                sendItem(c, r.seq(), r.missionType(), true);
            }
        } else if (m instanceof MissionRequest) {
            MissionRequest r = (MissionRequest) m;
            if (forMe(r.targetSystem())) {
                sendItem(c, r.seq(), r.missionType(), false);
            }
        } else if (m instanceof MissionClearAll) {
            MissionClearAll r = (MissionClearAll) m;
            if (!forMe(r.targetSystem())) {
                return;
            }
            if (r.missionType() != 0) {
                c.send(new MissionAck(c.peerSys(), c.peerComp(), MavMissionResult.UNSUPPORTED, r.missionType()));
                return;
            }
            if (upLink != null && (c.peerSys() != upSys || c.peerComp() != upComp)) {
                c.send(new MissionAck(c.peerSys(), c.peerComp(), MavMissionResult.DENIED, 0));
                return;
            }
            upLink = null;
            v.clearMission();
            c.send(new MissionAck(c.peerSys(), c.peerComp(), MavMissionResult.ACCEPTED, 0));
        } else if (m instanceof MissionSetCurrent) {
            MissionSetCurrent s = (MissionSetCurrent) m;
            if (!forMe(s.targetSystem())) {
                return;
            }
            // as ArduPilot: answered with MISSION_CURRENT carrying the asked seq (even 0), nothing when refused
            if (setCurrent(s.seq(), true)) {
                c.send(missionCurrent(s.seq()));
            }
        }
        // MISSION_ACK from the GCS closes a download: nothing to do (downloads are stateless)
    }

    private void guidedItem(Connection c, int current, int frame, int latE7, int lonE7, float alt) {
        Mode g = v.modes().current();
        if (!g.inGuidedMode()) {
            c.send(new MissionAck(c.peerSys(), c.peerComp(), MavMissionResult.ERROR, 0));
            return;
        }
        boolean ok;
        if (current == 3) {
            ok = g.setDestinationAltitude(v.zOf(frame, alt));
        } else {
            double x = latE7 == 0 && lonE7 == 0 ? v.target().px : v.northOf(latE7);
            double y = latE7 == 0 && lonE7 == 0 ? v.target().py : v.eastOf(lonE7);
            ok = g.setDestination(x, y, v.zOf(frame, alt));
        }
        c.send(new MissionAck(c.peerSys(), c.peerComp(), ok ? MavMissionResult.ACCEPTED : MavMissionResult.ERROR, 0));
    }

    private void receiveItem(Connection c, int seq, int missionType, MissionItem item, boolean isInt) {
        if (missionType != 0) {
            c.send(new MissionAck(c.peerSys(), c.peerComp(), MavMissionResult.UNSUPPORTED, missionType));
            return;
        }
        if (!isInt && !itemWarningSent) {
            itemWarningSent = true;
            v.statustext(MavSeverity.WARNING, "got MISSION_ITEM; GCS should send MISSION_ITEM_INT");
        }
        if (upLink == null) {
            // no upload in progress: ArduPilot answers with an error
            c.send(new MissionAck(c.peerSys(), c.peerComp(), MavMissionResult.ERROR, 0));
            return;
        }
        if (seq != upExpected) {
            // as ArduPilot: refused, the upload goes on (the request is repeated after a second)
            upLink.send(new MissionAck(c.peerSys(), c.peerComp(), MavMissionResult.INVALID_SEQUENCE, 0));
            return;
        }
        if (c.peerSys() != upSys || c.peerComp() != upComp) {
            upLink.send(new MissionAck(c.peerSys(), c.peerComp(), MavMissionResult.DENIED, 0));
            return;
        }
        int bad = MissionConversion.validate(item);
        if (bad != MavMissionResult.ACCEPTED) {
            upLink.send(new MissionAck(c.peerSys(), c.peerComp(), bad, 0));
            upLink = null;
            return;
        }
        upItems.add(MissionConversion.stored(item));
        upExpected++;
        upLastReceiveS = v.timeS();
        if (upExpected >= upCount) {
            Connection link = upLink;
            upLink = null;
            v.installMission(new ArrayList<>(upItems));
            link.send(new Statustext(MavSeverity.INFO, "Flight plan received", 0, 0));
            link.send(new MissionAck(c.peerSys(), c.peerComp(), MavMissionResult.ACCEPTED, 0));
        } else {
            requestItem();
        }
    }

    /** Asks for the next item with MISSION_REQUEST, as ArduPilot 4.7 does whatever the GCS sends. */
    private void requestItem() {
        if (upLink == null) {
            return;
        }
        upLink.send(new MissionRequest(upSys, upComp, upExpected, 0));
        upLastRequestS = v.timeS();
    }

    private void missionUploadTimeout() {
        if (upLink == null) {
            return;
        }
        double now = v.timeS();
        if (now - upLastReceiveS > UPLOAD_TIMEOUT_S) {
            upLink.send(new MissionAck(upSys, upComp, MavMissionResult.OPERATION_CANCELLED, 0));
            upLink.send(new Statustext(MavSeverity.WARNING, "Mission upload timeout", 0, 0));
            upLink = null;
            return;
        }
        if (now - upLastRequestS > UPLOAD_REPEAT_S) {
            requestItem();
        }
    }

    private void sendItem(Connection c, int seq, int missionType, boolean asInt) {
        List<MissionItem> mission = v.mission();
        if (missionType != 0) {
            c.send(new MissionAck(c.peerSys(), c.peerComp(), MavMissionResult.UNSUPPORTED, missionType));
            return;
        }
        if (asInt && upLink != null) {
            // someone is uploading: ArduPilot refuses downloads until it is done
            c.send(new MissionAck(c.peerSys(), c.peerComp(), MavMissionResult.DENIED, 0));
            return;
        }
        if (seq < 0 || seq >= mission.size()) {
            if (asInt) {
                c.send(new MissionCount(c.peerSys(), c.peerComp(), mission.size(), 0));
            }
            c.send(new MissionAck(c.peerSys(), c.peerComp(), MavMissionResult.INVALID_SEQUENCE, missionType));
            return;
        }
        MissionItem it = seq == 0 ? v.homeItem() : mission.get(seq);
        // ArduPilot's rule, literally: current = 1 when the item's command id equals the current nav item's index
        int current = it.command() == v.missionRunner().currentNavIndex() ? 1 : 0;
        if (asInt) {
            c.send(new MissionItemInt(c.peerSys(), c.peerComp(), seq, it.frame(), it.command(), current, it.autocontinue(), it.param1(),
                    it.param2(), it.param3(), it.param4(), it.latE7(), it.lonE7(), it.altM(), 0));
        } else {
            if (!requestWarningSent) {
                requestWarningSent = true;
                v.statustext(MavSeverity.WARNING, "got MISSION_REQUEST; use MISSION_REQUEST_INT!");
            }
            c.send(new org.ardusim.mavlink.messages.MissionItem(c.peerSys(), c.peerComp(), seq, it.frame(), it.command(), current,
                    it.autocontinue(), it.param1(), it.param2(), it.param3(), it.param4(), (float) (it.latE7() / 1e7),
                    (float) (it.lonE7() / 1e7), it.altM(), 0));
        }
    }

    /** A link closed: an upload bound to it is abandoned (the stored mission is unchanged). */
    void linkClosed(Connection c) {
        if (c == upLink) {
            upLink = null;
            upItems.clear();
        }
    }

    boolean uploadInProgress() {
        return upLink != null;
    }
}
