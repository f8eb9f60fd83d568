package org.ardusim.copter;

import java.util.Arrays;
import java.util.List;
import org.ardusim.link.EventLoop;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mavlink.MavFrame;
import org.ardusim.mavlink.MavMissionResult;
import org.ardusim.mavlink.MavResult;
import org.ardusim.mavlink.MavlinkFrame;
import org.ardusim.mavlink.messages.CommandAck;
import org.ardusim.mavlink.messages.CommandLong;
import org.ardusim.mavlink.messages.MissionAck;
import org.ardusim.mavlink.messages.MissionClearAll;
import org.ardusim.mavlink.messages.MissionCount;
import org.ardusim.mavlink.messages.MissionCurrent;
import org.ardusim.mavlink.messages.MissionItemInt;
import org.ardusim.mavlink.messages.MissionRequest;
import org.ardusim.mavlink.messages.MissionRequestInt;
import org.ardusim.mavlink.messages.MissionRequestList;
import org.ardusim.mavlink.messages.MissionSetCurrent;
import org.ardusim.mission.MissionItem;

/**
 * The MAVLink mission sub-protocol of one Controller (mission type MISSION), kept apart from commands and
 * telemetry as MAVSDK keeps its mission transfer client: clear, upload, download and set-current are small
 * work items, each with its own states (the Controller's {@code MISSION_*} states), one {@code process<Message>}
 * handler per message it reacts to and a {@code processTimeout}. One work item runs at a time; the Controller's
 * request queue decides which.
 *
 * <p>On the wire: items always go as MISSION_ITEM_INT, whether the vehicle asks with MISSION_REQUEST_INT or with
 * the legacy MISSION_REQUEST that ArduCopter 4.7 sends (its handler takes MISSION_ITEM_INT for either; a float
 * MISSION_ITEM would round 1e-7-degree coordinates). Downloads ask with MISSION_REQUEST_INT and still read a
 * legacy MISSION_ITEM answer (an old vehicle), marking the result as float positions. During an upload a
 * MISSION_ACK INVALID_SEQUENCE is not an end: ArduPilot sends it for a duplicate item (our resend crossing its
 * next request) and keeps the transfer going. Set-current uses MAV_CMD_DO_SET_MISSION_CURRENT (acknowledged,
 * DENIED for a missing item) and falls back to MISSION_SET_CURRENT, confirmed by MISSION_CURRENT(seq), when
 * the vehicle does not know the command.
 *
 * <p>Loop-confined: every method runs on the Controller's loop, and its timer is a timer of that loop (a
 * {@code ManualLoop} in tests: a fake clock, with a recording {@link Host} instead of a link).
 */
final class MissionTransfer extends Transfer {
    /** MAV_MISSION_TYPE_MISSION. */
    static final int MISSION = 0;

    private final int gcsSysId;
    private final long stepNanos;
    private final int stepRetries;
    private final long currentNanos;
    private final int currentRetries;

    MissionTransfer(EventLoop loop, Host host, ControllerConfig cfg) {
        super(loop, host);
        this.gcsSysId = cfg.gcsSysId();
        this.stepNanos = cfg.missionTimeout().toNanos();
        this.stepRetries = cfg.missionRetries();
        this.currentNanos = cfg.commandTimeout().toNanos();
        this.currentRetries = cfg.commandRetries();
    }

    /** An upload of {@code items} (index = seq; ArduPilot keeps its own home as item 0). */
    Upload upload(List<MissionItem> items) {
        return new Upload(List.copyOf(items));
    }

    Download download() {
        return new Download();
    }

    Clear clear() {
        return new Clear();
    }

    SetCurrent setCurrent(int seq) {
        return new SetCurrent(seq);
    }

    /**
     * Hands a mission-protocol frame to the running work item; true when the frame is one of this protocol's
     * messages (whether or not a work item wanted it).
     */
    boolean onFrame(MavlinkFrame f) {
        int id = f.msgId();
        if (id == MissionRequestInt.ID) {
            MissionRequestInt m = MissionRequestInt.decode(f.reader());
            if (forUs(m.targetSystem(), m.missionType()) && running() != null) {
                mission().processMissionRequest(m.seq(), false);
            }
        } else if (id == MissionRequest.ID) {
            MissionRequest m = MissionRequest.decode(f.reader());
            if (forUs(m.targetSystem(), m.missionType()) && running() != null) {
                mission().processMissionRequest(m.seq(), true);
            }
        } else if (id == MissionCount.ID) {
            MissionCount m = MissionCount.decode(f.reader());
            if (forUs(m.targetSystem(), m.missionType()) && running() != null) {
                mission().processMissionCount(m.count());
            }
        } else if (id == MissionItemInt.ID) {
            MissionItemInt m = MissionItemInt.decode(f.reader());
            if (forUs(m.targetSystem(), m.missionType()) && running() != null) {
                mission().processMissionItem(m, false);
            }
        } else if (id == org.ardusim.mavlink.messages.MissionItem.ID) {
            org.ardusim.mavlink.messages.MissionItem m = org.ardusim.mavlink.messages.MissionItem.decode(f.reader());
            if (forUs(m.targetSystem(), m.missionType()) && running() != null) {
                mission().processMissionItem(fromFloat(m), true);
            }
        } else if (id == MissionAck.ID) {
            MissionAck m = MissionAck.decode(f.reader());
            if (forUs(m.targetSystem(), m.missionType()) && running() != null) {
                mission().processMissionAck(m.type());
            }
        } else {
            return false;
        }
        return true;
    }

    /** MISSION_CURRENT (also telemetry, which the Controller keeps). */
    void processMissionCurrent(MissionCurrent mc) {
        if (running() != null) {
            mission().processMissionCurrent(mc.seq());
        }
    }

    /** A COMMAND_ACK; true when the running work item was waiting for it. */
    boolean processCommandAck(CommandAck a) {
        return running() != null && mission().processCommandAck(a);
    }

    private Mission mission() {
        return (Mission) running();
    }

    /** Answers addressed to us, or broadcast (0), of the mission type: another GCS's transfer must not drive ours. */
    private boolean forUs(int targetSystem, int missionType) {
        return (targetSystem == 0 || targetSystem == gcsSysId) && missionType == MISSION;
    }

    private static CommandResult.Status statusOf(int missionResult) {
        return switch (missionResult) {
            case MavMissionResult.DENIED -> CommandResult.Status.DENIED;
            case MavMissionResult.UNSUPPORTED, MavMissionResult.UNSUPPORTED_FRAME -> CommandResult.Status.UNSUPPORTED;
            case MavMissionResult.OPERATION_CANCELLED -> CommandResult.Status.CANCELLED;
            default -> CommandResult.Status.FAILED;
        };
    }

    // ---- the wire form of an item ----------------------------------------------------------------------

    /** {@code item} as MISSION_ITEM_INT {@code seq}: integer frame, degrees × 1e7, params and altitude as float32. */
    static MissionItemInt toWire(int targetSys, int targetComp, int seq, MissionItem it) {
        return new MissionItemInt(targetSys, targetComp, seq, intFrame(it.frame()), it.command(), seq == 0 ? 1 : 0,
                it.autoContinue() ? 1 : 0, (float) it.param1(), (float) it.param2(), (float) it.param3(),
                (float) it.param4(), it.latE7(), it.lonE7(), (float) it.altM(), MISSION);
    }

    /** A MISSION_ITEM_INT read back, as the project's item (frames in their plain form, e.g. 6 → 3). */
    static MissionItem fromWire(MissionItemInt m) {
        return new MissionItem(m.command(), plainFrame(m.frame()), m.param1(), m.param2(), m.param3(), m.param4(),
                m.x() / 1e7, m.y() / 1e7, m.z(), m.autocontinue() != 0);
    }

    /** A legacy float MISSION_ITEM in the integer form (its float degrees rounded to 1e-7). */
    static MissionItemInt fromFloat(org.ardusim.mavlink.messages.MissionItem m) {
        return new MissionItemInt(m.targetSystem(), m.targetComponent(), m.seq(), intFrame(m.frame()), m.command(),
                m.current(), m.autocontinue(), m.param1(), m.param2(), m.param3(), m.param4(),
                (int) Math.round(m.x() * 1e7), (int) Math.round(m.y() * 1e7), m.z(), m.missionType());
    }

    static int intFrame(int frame) {
        return switch (frame) {
            case MavFrame.GLOBAL -> MavFrame.GLOBAL_INT;
            case MavFrame.GLOBAL_RELATIVE_ALT -> MavFrame.GLOBAL_RELATIVE_ALT_INT;
            case MavFrame.GLOBAL_TERRAIN_ALT -> MavFrame.GLOBAL_TERRAIN_ALT_INT;
            default -> frame;
        };
    }

    static int plainFrame(int frame) {
        return switch (frame) {
            case MavFrame.GLOBAL_INT -> MavFrame.GLOBAL;
            case MavFrame.GLOBAL_RELATIVE_ALT_INT -> MavFrame.GLOBAL_RELATIVE_ALT;
            case MavFrame.GLOBAL_TERRAIN_ALT_INT -> MavFrame.GLOBAL_TERRAIN_ALT;
            default -> frame;
        };
    }

    // ---- work items -------------------------------------------------------------------------------------

    /** A mission work item: the mission messages it may react to. */
    abstract class Mission extends WorkItem {
        Mission(String name) {
            super(name);
        }

        void processMissionRequest(int seq, boolean legacy) {
        }

        void processMissionCount(int count) {
        }

        void processMissionItem(MissionItemInt m, boolean legacy) {
        }

        void processMissionAck(int result) {
        }

        void processMissionCurrent(int seq) {
        }

        boolean processCommandAck(CommandAck a) {
            return false;
        }

        /** A refusal in a MISSION_ACK, with the vehicle's own words when it sent any. */
        final CommandResult refused(int result, String where) {
            String why = host.vehicleTexts();
            return CommandResult.of(statusOf(result), "mission rejected: " + MavMissionResult.name(result) + where
                    + (why == null ? "" : " (" + why + ")"));
        }

        /** Gives up after the retries (then tells the vehicle to reset its side when {@code cancel}). */
        final boolean exhausted(int retries, String waitedFor, boolean cancel) {
            if (cancel && attempts >= retries) {
                cancelOnVehicle();
            }
            return exhausted(retries, waitedFor);
        }

        final void cancelOnVehicle() {
            send(new MissionAck(host.targetSystem(), host.targetComponent(), MavMissionResult.OPERATION_CANCELLED,
                    MISSION));
        }
    }

    /** Send wp list: MISSION_COUNT, then one MISSION_ITEM_INT per request, until the vehicle's MISSION_ACK. */
    final class Upload extends Mission {
        final List<MissionItem> items;
        int lastSent = -1;
        int highestRequested = -1;
        /** The vehicle asked with the legacy MISSION_REQUEST (answered with MISSION_ITEM_INT all the same). */
        boolean legacyRequests;

        Upload(List<MissionItem> items) {
            super("sendMission (" + items.size() + " items)");
            this.items = items;
        }

        @Override
        void start() {
            enter(ControllerState.MISSION_UPLOAD_WAIT_REQUEST);
            sendCount();
            armTimer(this, stepNanos);
        }

        private void sendCount() {
            send(new MissionCount(host.targetSystem(), host.targetComponent(), items.size(), MISSION));
        }

        private void sendItem(int seq) {
            lastSent = seq;
            send(toWire(host.targetSystem(), host.targetComponent(), seq, items.get(seq)));
        }

        @Override
        void processMissionRequest(int seq, boolean legacy) {
            if (seq < 0 || seq >= items.size()) {
                cancelOnVehicle();
                finish(CommandResult.of(CommandResult.Status.FAILED, "vehicle requested item " + seq + " of a "
                        + items.size() + "-item mission"));
                return;
            }
            legacyRequests |= legacy;
            highestRequested = Math.max(highestRequested, seq);
            attempts = 0;
            enter(ControllerState.MISSION_UPLOAD_SENDING_ITEMS);
            sendItem(seq);
            armTimer(this, stepNanos);
        }

        @Override
        void processMissionAck(int result) {
            if (result == MavMissionResult.INVALID_SEQUENCE) {
                return; // a duplicate item: ArduPilot keeps asking for the one it wants
            }
            if (result != MavMissionResult.ACCEPTED) {
                finish(refused(result, lastSent >= 0 ? " at item " + lastSent : ""));
            } else if (!items.isEmpty() && highestRequested < items.size() - 1) {
                finish(CommandResult.of(CommandResult.Status.FAILED, "vehicle accepted the mission after item "
                        + highestRequested + " of " + items.size()));
            } else {
                finish(CommandResult.success(items.size() + " items sent"));
            }
        }

        @Override
        void processTimeout() {
            boolean waitingFirst = state == ControllerState.MISSION_UPLOAD_WAIT_REQUEST;
            if (exhausted(stepRetries, waitingFirst ? "MISSION_REQUEST"
                    : "MISSION_REQUEST/MISSION_ACK after item " + lastSent, true)) {
                return;
            }
            if (waitingFirst) {
                sendCount();
            } else {
                sendItem(lastSent);
            }
            armTimer(this, stepNanos);
        }
    }

    /** Get wp list: MISSION_REQUEST_LIST, MISSION_COUNT, one MISSION_REQUEST_INT per item, then MISSION_ACK. */
    final class Download extends Mission {
        private MissionItem[] received = new MissionItem[0];
        private int next;
        /** Some item came as a float MISSION_ITEM: its position is only float32-exact. */
        boolean floatPositions;

        Download() {
            super("getMission");
        }

        /** The items received, in seq order (complete once the work item succeeded). */
        List<MissionItem> items() {
            return List.copyOf(Arrays.asList(received).subList(0, next));
        }

        @Override
        void start() {
            enter(ControllerState.MISSION_DOWNLOAD_WAIT_COUNT);
            send(new MissionRequestList(host.targetSystem(), host.targetComponent(), MISSION));
            armTimer(this, stepNanos);
        }

        private void request(int seq) {
            send(new MissionRequestInt(host.targetSystem(), host.targetComponent(), seq, MISSION));
        }

        private void ack() {
            send(new MissionAck(host.targetSystem(), host.targetComponent(), MavMissionResult.ACCEPTED, MISSION));
        }

        @Override
        void processMissionCount(int count) {
            if (state != ControllerState.MISSION_DOWNLOAD_WAIT_COUNT) {
                return;
            }
            received = new MissionItem[count];
            next = 0;
            attempts = 0;
            if (count == 0) {
                ack();
                finish(CommandResult.success("empty mission"));
                return;
            }
            enter(ControllerState.MISSION_DOWNLOAD_WAIT_ITEM);
            request(0);
            armTimer(this, stepNanos);
        }

        @Override
        void processMissionItem(MissionItemInt m, boolean legacy) {
            if (state != ControllerState.MISSION_DOWNLOAD_WAIT_ITEM || m.seq() != next) {
                return;
            }
            received[next++] = fromWire(m);
            floatPositions |= legacy;
            attempts = 0;
            if (next == received.length) {
                ack();
                finish(CommandResult.success(next + " items received"));
            } else {
                request(next);
                armTimer(this, stepNanos);
            }
        }

        @Override
        void processMissionAck(int result) {
            if (result != MavMissionResult.ACCEPTED) {
                finish(refused(result, state == ControllerState.MISSION_DOWNLOAD_WAIT_ITEM ? " at item " + next : ""));
            }
        }

        @Override
        void processTimeout() {
            boolean waitingCount = state == ControllerState.MISSION_DOWNLOAD_WAIT_COUNT;
            if (exhausted(stepRetries, waitingCount ? "MISSION_COUNT" : "MISSION_ITEM " + next, true)) {
                return;
            }
            if (waitingCount) {
                send(new MissionRequestList(host.targetSystem(), host.targetComponent(), MISSION));
            } else {
                request(next);
            }
            armTimer(this, stepNanos);
        }
    }

    /** MISSION_CLEAR_ALL, until its MISSION_ACK. */
    final class Clear extends Mission {
        Clear() {
            super("clearMission");
        }

        @Override
        void start() {
            enter(ControllerState.MISSION_CLEAR_WAIT_ACK);
            send(new MissionClearAll(host.targetSystem(), host.targetComponent(), MISSION));
            armTimer(this, stepNanos);
        }

        @Override
        void processMissionAck(int result) {
            finish(result == MavMissionResult.ACCEPTED ? CommandResult.success("mission cleared")
                    : refused(result, ""));
        }

        @Override
        void processTimeout() {
            if (!exhausted(stepRetries, "MISSION_ACK", false)) {
                send(new MissionClearAll(host.targetSystem(), host.targetComponent(), MISSION));
                armTimer(this, stepNanos);
            }
        }
    }

    /**
     * Makes {@code seq} current: MAV_CMD_DO_SET_MISSION_CURRENT until its COMMAND_ACK; a vehicle that does not
     * know it gets MISSION_SET_CURRENT, confirmed by a MISSION_CURRENT carrying that seq.
     */
    final class SetCurrent extends Mission {
        final int seq;
        /** Using MISSION_SET_CURRENT (the vehicle answered the command UNSUPPORTED). */
        boolean legacy;

        SetCurrent(int seq) {
            super("setCurrentWaypoint " + seq);
            this.seq = seq;
        }

        @Override
        void start() {
            enter(ControllerState.MISSION_SET_CURRENT_WAIT);
            sendRequest();
            armTimer(this, currentNanos);
        }

        private void sendRequest() {
            if (legacy) {
                send(new MissionSetCurrent(host.targetSystem(), host.targetComponent(), seq));
            } else {
                send(new CommandLong(host.targetSystem(), host.targetComponent(), MavCmd.DO_SET_MISSION_CURRENT,
                        Math.min(255, attempts), seq, 0, 0, 0, 0, 0, 0));
            }
        }

        @Override
        boolean processCommandAck(CommandAck a) {
            if (legacy || a.command() != MavCmd.DO_SET_MISSION_CURRENT) {
                return false;
            }
            switch (a.result()) {
                case MavResult.ACCEPTED -> finish(CommandResult.success("current waypoint " + seq));
                case MavResult.IN_PROGRESS -> armTimer(this, 3 * currentNanos);
                case MavResult.UNSUPPORTED -> {
                    legacy = true;
                    attempts = 0;
                    sendRequest();
                    armTimer(this, currentNanos);
                }
                default -> {
                    String why = host.vehicleTexts();
                    CommandResult.Status st = a.result() == MavResult.DENIED ? CommandResult.Status.DENIED
                            : a.result() == MavResult.TEMPORARILY_REJECTED ? CommandResult.Status.BUSY
                            : CommandResult.Status.FAILED;
                    finish(CommandResult.of(st, why != null ? why : "DO_SET_MISSION_CURRENT " + seq + " "
                            + MavResult.name(a.result()) + (a.result() == MavResult.DENIED
                            ? " (the vehicle has no item " + seq + ")" : "")));
                }
            }
            return true;
        }

        @Override
        void processMissionCurrent(int current) {
            if (legacy && current == seq) {
                finish(CommandResult.success("current waypoint " + seq));
            }
        }

        @Override
        void processTimeout() {
            if (!exhausted(currentRetries, legacy ? "MISSION_CURRENT " + seq : "COMMAND_ACK", false)) {
                sendRequest();
                armTimer(this, currentNanos);
            }
        }
    }
}
