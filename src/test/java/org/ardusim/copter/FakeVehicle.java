package org.ardusim.copter;

import java.nio.ByteBuffer;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.ardusim.link.InMemoryLink;
import org.ardusim.link.LinkHandler;
import org.ardusim.mavlink.CopterMode;
import org.ardusim.mavlink.MavAutopilot;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mavlink.MavMissionResult;
import org.ardusim.mavlink.MavModeFlag;
import org.ardusim.mavlink.MavParamType;
import org.ardusim.mavlink.MavResult;
import org.ardusim.mavlink.MavSeverity;
import org.ardusim.mavlink.MavSysStatusSensor;
import org.ardusim.mavlink.MavType;
import org.ardusim.mavlink.MavlinkEncoder;
import org.ardusim.mavlink.MavlinkFrame;
import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MavlinkParser;
import org.ardusim.mavlink.messages.CommandAck;
import org.ardusim.mavlink.messages.CommandInt;
import org.ardusim.mavlink.messages.CommandLong;
import org.ardusim.mavlink.messages.EkfStatusReport;
import org.ardusim.mavlink.messages.GlobalPositionInt;
import org.ardusim.mavlink.messages.GpsRawInt;
import org.ardusim.mavlink.messages.Heartbeat;
import org.ardusim.mavlink.messages.MissionAck;
import org.ardusim.mavlink.messages.MissionClearAll;
import org.ardusim.mavlink.messages.MissionCount;
import org.ardusim.mavlink.messages.MissionCurrent;
import org.ardusim.mavlink.messages.MissionItemInt;
import org.ardusim.mavlink.messages.MissionRequest;
import org.ardusim.mavlink.messages.MissionRequestInt;
import org.ardusim.mavlink.messages.MissionRequestList;
import org.ardusim.mavlink.messages.MissionSetCurrent;
import org.ardusim.mavlink.messages.ParamRequestRead;
import org.ardusim.mavlink.messages.ParamSet;
import org.ardusim.mavlink.messages.ParamValue;
import org.ardusim.mavlink.messages.Statustext;
import org.ardusim.mavlink.messages.SysStatus;
import org.ardusim.mission.MissionItem;

/**
 * A scripted MAVLink peer on the far end of an in-memory link: records what the Controller sends and
 * answers only what a test enables. No sockets, no threads, no sleeps.
 */
final class FakeVehicle implements LinkHandler {
    final InMemoryLink link;
    final List<MavlinkMessage> received = new ArrayList<>();
    /** COMMAND_LONG id → MAV_RESULT to answer; absent = stay silent. */
    final Map<Integer, Integer> commandResults = new HashMap<>();
    /** COMMAND_LONG id → STATUSTEXT sent just before the ACK (after it when {@link #textsAfterAck}). */
    final Map<Integer, String> commandTexts = new HashMap<>();
    final Map<String, Float> params = new HashMap<>();
    final Set<String> readOnlyParams = new HashSet<>();
    final List<MissionItemInt> stored = new ArrayList<>();
    CopterMode mode = CopterMode.STABILIZE;
    boolean armed;
    boolean missions = true;
    boolean answerSetCurrent = true;
    int rejectItem = -1;
    int rejectResult = MavMissionResult.INVALID_PARAM1;
    int dropItemRequestsOnce = -1;
    /** Ask for items with the legacy MISSION_REQUEST, as ArduCopter 4.7 does. */
    boolean legacyRequests;
    /** Send a command's STATUSTEXT after its COMMAND_ACK, as ArduPilot (whose texts are queued) does. */
    boolean textsAfterAck;
    /** Store items as ArduCopter does ({@link ArduCopterMissionRules}), item 0 being the vehicle's home. */
    boolean arduCopterStorage;
    private int uploadCount;
    private final MavlinkEncoder enc = new MavlinkEncoder(1, 1);
    private final MavlinkParser parser = new MavlinkParser(this::onFrame);
    private final byte[] buf = new byte[MavlinkFrame.MAX_FRAME_LENGTH];

    FakeVehicle(InMemoryLink link) {
        this.link = link;
        commandResults.put(MavCmd.SET_MESSAGE_INTERVAL, MavResult.ACCEPTED);
        commandResults.put(MavCmd.REQUEST_MESSAGE, MavResult.ACCEPTED);
        commandResults.put(MavCmd.DO_SET_MISSION_CURRENT, MavResult.UNSUPPORTED);
        link.open(this);
    }

    @Override
    public void onConnected() {
    }

    @Override
    public void onBytes(ByteBuffer data) {
        parser.feed(data);
    }

    @Override
    public void onDisconnected(String reason) {
    }

    void send(MavlinkMessage m) {
        int n = enc.encode(m, false, buf, 0);
        link.send(buf, 0, n);
    }

    void heartbeat() {
        send(new Heartbeat(MavType.QUADROTOR, MavAutopilot.ARDUPILOTMEGA,
                MavModeFlag.CUSTOM_MODE_ENABLED | (armed ? MavModeFlag.SAFETY_ARMED : 0), mode.number(), 4, 3));
    }

    void position(double lat, double lon, double relAltM) {
        send(new GlobalPositionInt(1000, (int) Math.round(lat * 1e7), (int) Math.round(lon * 1e7),
                (int) Math.round((relAltM + 10) * 1000), (int) Math.round(relAltM * 1000), 0, 0, 0, 9000));
    }

    void statustext(String text) {
        send(new Statustext(MavSeverity.CRITICAL, text, 0, 0));
    }

    /** What ArduPilot publishes about being ready to arm: SYS_STATUS pre-arm bit, EKF flags, GPS fix. */
    void readiness(boolean preArmHealthy, int ekfFlags, int gpsFix) {
        long bit = MavSysStatusSensor.PREARM_CHECK;
        send(new SysStatus(bit, bit, preArmHealthy ? bit : 0, 0, 12600, 0, 100, 0, 0, 0, 0, 0, 0, 0, 0, 0));
        send(new EkfStatusReport(ekfFlags, 0, 0, 0, 0, 0, 0));
        send(new GpsRawInt(0, gpsFix, 0, 0, 0, 0, 0, 0, 0, 10, 0, 0, 0, 0, 0, 0));
    }

    private void requestItem(int seq) {
        send(legacyRequests ? new MissionRequest(255, 190, seq, 0) : new MissionRequestInt(255, 190, seq, 0));
    }

    private MissionItemInt store(MissionItemInt it) {
        if (!arduCopterStorage) {
            return it;
        }
        if (it.seq() == 0) {
            return new MissionItemInt(255, 190, 0, 0, 16, 0, 1, 0, 0, 0, 0, 394820000, -3460000, 10, 0);
        }
        MissionItem kept = ArduCopterMissionRules.kept(MissionTransfer.fromWire(it)).orElseThrow();
        return new MissionItemInt(255, 190, it.seq(), kept.frame(), kept.command(), 0, 1, (float) kept.param1(),
                (float) kept.param2(), (float) kept.param3(), (float) kept.param4(), kept.latE7(), kept.lonE7(),
                (float) kept.altM(), 0);
    }

    <T> List<T> got(Class<T> type) {
        List<T> out = new ArrayList<>();
        for (MavlinkMessage m : received) {
            if (type.isInstance(m)) {
                out.add(type.cast(m));
            }
        }
        return out;
    }

    /** COMMAND_LONGs received with this command id. */
    List<CommandLong> commands(int command) {
        List<CommandLong> out = new ArrayList<>();
        for (CommandLong c : got(CommandLong.class)) {
            if (c.command() == command) {
                out.add(c);
            }
        }
        return out;
    }

    private void onFrame(MavlinkFrame f) {
        MavlinkMessage m = f.decode();
        received.add(m);
        if (m instanceof CommandInt ci) {
            Integer res = commandResults.get(ci.command());
            if (res != null) {
                send(new CommandAck(ci.command(), res, 0, 0, 255, 190));
            }
        } else if (m instanceof CommandLong c) {
            Integer res = commandResults.get(c.command());
            if (res != null) {
                String t = commandTexts.get(c.command());
                if (t != null && !textsAfterAck) {
                    statustext(t);
                }
                if (res == MavResult.ACCEPTED && c.command() == MavCmd.DO_SET_MODE) {
                    mode = CopterMode.of((long) c.param2());
                } else if (res == MavResult.ACCEPTED && c.command() == MavCmd.COMPONENT_ARM_DISARM) {
                    armed = c.param1() == 1f;
                }
                send(new CommandAck(c.command(), res, 0, 0, 255, 190));
                if (t != null && textsAfterAck) {
                    statustext(t);
                }
            }
        } else if (m instanceof ParamRequestRead r) {
            Float v = params.get(r.paramId());
            if (v != null) {
                send(new ParamValue(r.paramId(), v, MavParamType.REAL32, params.size(), 0));
            }
        } else if (m instanceof ParamSet s) {
            if (params.containsKey(s.paramId())) {
                if (!readOnlyParams.contains(s.paramId())) {
                    params.put(s.paramId(), s.paramValue());
                }
                send(new ParamValue(s.paramId(), params.get(s.paramId()), MavParamType.REAL32, params.size(), 0));
            }
        } else if (missions && m instanceof MissionCount c) {
            uploadCount = c.count();
            stored.clear();
            if (c.count() == 0) {
                send(new MissionAck(255, 190, MavMissionResult.ACCEPTED, 0));
            } else {
                requestItem(0);
            }
        } else if (missions && m instanceof MissionItemInt it) {
            if (it.seq() == rejectItem) {
                send(new MissionAck(255, 190, rejectResult, 0));
                return;
            }
            if (it.seq() == stored.size()) {
                stored.add(store(it));
            }
            if (stored.size() == uploadCount) {
                send(new MissionAck(255, 190, MavMissionResult.ACCEPTED, 0));
            } else if (dropItemRequestsOnce == stored.size()) {
                dropItemRequestsOnce = -1;
            } else {
                requestItem(stored.size());
            }
        } else if (missions && m instanceof MissionRequestList) {
            send(new MissionCount(255, 190, stored.size(), 0));
        } else if (missions && m instanceof MissionRequestInt r) {
            if (dropItemRequestsOnce == r.seq()) {
                dropItemRequestsOnce = -1;
                return;
            }
            if (r.seq() < stored.size()) {
                MissionItemInt m0 = stored.get(r.seq());
                send(new MissionItemInt(255, 190, m0.seq(), m0.frame(), m0.command(), m0.current(),
                        m0.autocontinue(), m0.param1(), m0.param2(), m0.param3(), m0.param4(), m0.x(), m0.y(),
                        m0.z(), m0.missionType()));
            }
        } else if (missions && m instanceof MissionClearAll) {
            stored.clear();
            send(new MissionAck(255, 190, MavMissionResult.ACCEPTED, 0));
        } else if (answerSetCurrent && m instanceof MissionSetCurrent s) {
            send(new MissionCurrent(s.seq(), stored.size(), 0, 0));
        }
    }
}
