package org.ardusim.copter;

import java.lang.reflect.Field;
import java.lang.reflect.Modifier;
import java.nio.ByteBuffer;
import java.time.Duration;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.function.Consumer;
import java.util.function.Function;
import java.util.function.Predicate;
import java.util.function.Supplier;
import org.ardusim.link.Cancellable;
import org.ardusim.link.EventLoop;
import org.ardusim.link.Link;
import org.ardusim.link.LinkHandler;
import org.ardusim.mavlink.CopterMode;
import org.ardusim.mavlink.MavAutopilot;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mavlink.MavDataStream;
import org.ardusim.mavlink.MavFrame;
import org.ardusim.mavlink.MavLandedState;
import org.ardusim.mavlink.MavMissionResult;
import org.ardusim.mavlink.MavModeFlag;
import org.ardusim.mavlink.MavParamType;
import org.ardusim.mavlink.MavResult;
import org.ardusim.mavlink.MavState;
import org.ardusim.mavlink.MavType;
import org.ardusim.mavlink.MavlinkEncoder;
import org.ardusim.mavlink.MavlinkFrame;
import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MavlinkParser;
import org.ardusim.mavlink.messages.BatteryStatus;
import org.ardusim.mavlink.messages.CommandAck;
import org.ardusim.mavlink.messages.CommandLong;
import org.ardusim.mavlink.messages.EkfStatusReport;
import org.ardusim.mavlink.messages.ExtendedSysState;
import org.ardusim.mavlink.messages.GlobalPositionInt;
import org.ardusim.mavlink.messages.GpsRawInt;
import org.ardusim.mavlink.messages.Heartbeat;
import org.ardusim.mavlink.messages.HomePosition;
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
import org.ardusim.mavlink.messages.ParamRequestRead;
import org.ardusim.mavlink.messages.ParamSet;
import org.ardusim.mavlink.messages.ParamValue;
import org.ardusim.mavlink.messages.RcChannelsOverride;
import org.ardusim.mavlink.messages.RequestDataStream;
import org.ardusim.mavlink.messages.SetPositionTargetGlobalInt;
import org.ardusim.mavlink.messages.SetPositionTargetLocalNed;
import org.ardusim.mavlink.messages.Statustext;
import org.ardusim.mavlink.messages.SysStatus;
import org.ardusim.mission.MissionItem;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Drives one flight controller over one {@link Link}: the paper's Controller, as an event-driven state
 * machine on the link's loop instead of a thread. It sends a GCS heartbeat at 1 Hz, asks for the telemetry
 * streams, keeps an immutable {@link Telemetry} snapshot, and runs the requests of {@link Copter} one at a
 * time: simple command + ACK, throttle-on (no ACK), send mission, get mission, and parameters.
 *
 * <p>Threading: every field below is confined to the loop, except {@code snapshot} and {@code state}
 * (volatile, written on the loop) and the listener list. Public methods post a task and return a future.
 * The one method that changes the state is {@link #setState}.
 */
public final class Controller implements Copter, AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(Controller.class);
    private static final int AUTOPILOT_COMPONENT = 1;
    private static final int MISSION_TYPE_MISSION = 0;
    private static final int TYPE_MASK_POSITION_ONLY = 0x0DF8;
    private static final int TYPE_MASK_VELOCITY_ONLY = 0x0DC7;
    private static final int RC_IGNORE = 65535;
    private static final int HOME_POSITION_ID = 242;
    private static final Map<Integer, String> COMMAND_NAMES = commandNames();

    private enum Kind { COMMAND, NO_ACK, PARAM_GET, PARAM_SET, SET_CURRENT, MISSION_CLEAR, MISSION_UPLOAD,
        MISSION_DOWNLOAD }

    /** One queued or in-flight request; loop-confined after submission. */
    private static final class Request {
        final Kind kind;
        final String name;
        final CompletableFuture<CommandResult> future = new CompletableFuture<>();
        boolean internal;
        Supplier<CommandResult> precheck;
        Runnable onSuccess;
        Consumer<CommandResult> onFailure;
        int attempts;
        long textMark;
        // COMMAND
        int command;
        float[] params;
        // NO_ACK
        MavlinkMessage[] messages;
        // PARAM_*
        String paramId;
        float paramValue;
        double value = Double.NaN;
        // SET_CURRENT
        int seq;
        // MISSION_*
        List<MissionItem> items;
        MissionItem[] received;
        int count;
        int lastSent = -1;
        int highestRequested = -1;
        boolean legacyItems;
        int nextSeq;

        Request(Kind kind, String name) {
            this.kind = kind;
            this.name = name;
        }
    }

    /** A condition on telemetry someone waits for (take-off altitude, goto target). */
    private static final class Waiter {
        final Predicate<Telemetry> done;
        final Function<Telemetry, String> abort;
        final CompletableFuture<CommandResult> future;
        final String what;
        Cancellable timer;

        Waiter(Predicate<Telemetry> done, Function<Telemetry, String> abort, CompletableFuture<CommandResult> f,
               String what) {
            this.done = done;
            this.abort = abort;
            this.future = f;
            this.what = what;
        }
    }

    private final Link link;
    private final EventLoop loop;
    private final ControllerConfig cfg;
    private final String uav;
    private final MavlinkParser parser;
    private final MavlinkEncoder encoder;
    private final byte[] tx = new byte[MavlinkFrame.MAX_FRAME_LENGTH];
    private final ArrayDeque<Request> queue = new ArrayDeque<>();
    private final List<Waiter> waiters = new ArrayList<>();
    private final CopyOnWriteArrayList<CopterListener> listeners = new CopyOnWriteArrayList<>();
    private final Map<String, Integer> paramTypes = new HashMap<>();
    private final String[] texts = new String[16];
    private final long commandTimeoutNanos;
    private final long missionTimeoutNanos;
    private final long heartbeatPeriodNanos;

    private volatile ControllerState state = ControllerState.CONNECTING;
    private volatile Telemetry snapshot;
    private volatile CompletableFuture<Void> ready = new CompletableFuture<>();
    private volatile CompletableFuture<Void> linkUp = new CompletableFuture<>();
    private boolean started;
    private Request current;
    private Cancellable requestTimer;
    private Cancellable tick;
    private Cancellable rcTimer;
    private int[] rcOverride;
    private int targetSys;
    private int targetComp = AUTOPILOT_COMPONENT;
    private long textCount;
    private boolean streamFallbackSent;
    private String lastLossReason = "no heartbeat yet";

    // telemetry under construction (loop-confined)
    private double lat = Double.NaN;
    private double lon = Double.NaN;
    private double altAmsl = Double.NaN;
    private double altRel = Double.NaN;
    private double east = Double.NaN;
    private double north = Double.NaN;
    private final double[] utm = {Double.NaN, Double.NaN, 0};
    private double vn = Double.NaN;
    private double ve = Double.NaN;
    private double vd = Double.NaN;
    private double heading = Double.NaN;
    private CopterMode mode;
    private long customMode = -1;
    private boolean armed;
    private int landedState = MavLandedState.UNDEFINED;
    private double voltage = Double.NaN;
    private int batteryPct = -1;
    private int consumedMah = -1;
    private int currentWp = -1;
    private int reachedWp = -1;
    private double homeLat = Double.NaN;
    private double homeLon = Double.NaN;
    private double homeAlt = Double.NaN;
    private double originLat;
    private double originLon;
    private Geo geo;
    private long lastHeartbeat;
    private long positionTime;
    private Readiness readiness = Readiness.UNKNOWN;

    public Controller(Link link, ControllerConfig config) {
        this.link = link;
        this.loop = link.loop();
        this.cfg = config;
        this.uav = "UAV " + config.uavId();
        this.targetSys = config.targetSysId();
        this.parser = new MavlinkParser(this::onFrame);
        this.encoder = new MavlinkEncoder(config.gcsSysId(), config.gcsCompId());
        this.commandTimeoutNanos = config.commandTimeout().toNanos();
        this.missionTimeoutNanos = config.missionTimeout().toNanos();
        this.heartbeatPeriodNanos = config.heartbeatPeriod().toNanos();
        this.originLat = config.originLatDeg();
        this.originLon = config.originLonDeg();
        this.snapshot = Telemetry.initial(config.uavId());
    }

    /** Opens the link and starts the heartbeat; returns this. Call once. */
    public Controller start() {
        loop.execute(() -> {
            if (started || state == ControllerState.CLOSED) {
                return;
            }
            started = true;
            link.open(new LinkHandler() {
                @Override
                public void onConnected() {
                    sendHeartbeat();
                }

                @Override
                public void onBytes(ByteBuffer data) {
                    parser.feed(data);
                }

                @Override
                public void onDisconnected(String reason) {
                    linkDown("link " + link.describe() + " down: " + reason);
                }
            });
            tick = loop.schedule(this::onTick, heartbeatPeriodNanos);
        });
        return this;
    }

    // ---- the state machine --------------------------------------------------------------------------------

    /** The only place the state changes; checks the move against {@link ControllerState#canGo}. */
    private void setState(ControllerState next) {
        ControllerState prev = state;
        if (prev == next) {
            return;
        }
        if (!prev.canGo(next)) {
            throw new IllegalStateException(uav + ": illegal transition " + prev + " -> " + next);
        }
        state = next;
        LOG.trace("{}: {} -> {}", uav, prev, next);
        publish();
        for (CopterListener l : listeners) {
            try {
                l.onStateChanged(cfg.uavId(), prev, next);
            } catch (RuntimeException e) {
                LOG.warn("{}: listener failed", uav, e);
            }
        }
    }

    private void submit(Request r) {
        loop.execute(() -> {
            switch (state) {
                case CLOSED -> r.future.complete(CommandResult.of(CommandResult.Status.CANCELLED,
                        uav + " controller closed"));
                case CONNECTING, LINK_LOST -> complete(r, CommandResult.of(CommandResult.Status.LINK_LOST,
                        uav + ": " + lastLossReason));
                default -> {
                    queue.add(r);
                    pump();
                }
            }
        });
    }

    private void pump() {
        while (state == ControllerState.IDLE && current == null && !queue.isEmpty()) {
            start(queue.poll());
        }
    }

    private void start(Request r) {
        if (r.precheck != null) {
            CommandResult bad = r.precheck.get();
            if (bad != null) {
                complete(r, bad);
                return;
            }
        }
        current = r;
        r.attempts = 0;
        r.textMark = textCount;
        switch (r.kind) {
            case COMMAND -> {
                setState(ControllerState.COMMAND_WAIT_ACK);
                sendCommandLong(r);
                armTimer(r, commandTimeoutNanos);
            }
            case NO_ACK -> {
                setState(ControllerState.SENDING_NO_ACK);
                for (MavlinkMessage m : r.messages) {
                    send(m);
                }
                finish(r, CommandResult.success("sent"));
            }
            case PARAM_GET -> {
                setState(ControllerState.PARAM_GET_WAIT_VALUE);
                send(new ParamRequestRead(targetSys, targetComp, r.paramId, -1));
                armTimer(r, commandTimeoutNanos);
            }
            case PARAM_SET -> {
                setState(ControllerState.PARAM_SET_WAIT_VALUE);
                sendParamSet(r);
                armTimer(r, commandTimeoutNanos);
            }
            case SET_CURRENT -> {
                setState(ControllerState.MISSION_SET_CURRENT_WAIT);
                send(new MissionSetCurrent(targetSys, targetComp, r.seq));
                armTimer(r, commandTimeoutNanos);
            }
            case MISSION_CLEAR -> {
                setState(ControllerState.MISSION_CLEAR_WAIT_ACK);
                send(new MissionClearAll(targetSys, targetComp, MISSION_TYPE_MISSION));
                armTimer(r, missionTimeoutNanos);
            }
            case MISSION_UPLOAD -> {
                r.count = r.items.size();
                setState(ControllerState.MISSION_UPLOAD_WAIT_REQUEST);
                send(new MissionCount(targetSys, targetComp, r.count, MISSION_TYPE_MISSION));
                armTimer(r, missionTimeoutNanos);
            }
            case MISSION_DOWNLOAD -> {
                setState(ControllerState.MISSION_DOWNLOAD_WAIT_COUNT);
                send(new MissionRequestList(targetSys, targetComp, MISSION_TYPE_MISSION));
                armTimer(r, missionTimeoutNanos);
            }
        }
    }

    private void armTimer(Request r, long nanos) {
        if (requestTimer != null) {
            requestTimer.cancel();
        }
        requestTimer = loop.schedule(() -> onTimeout(r), nanos);
    }

    /** A request's answer did not come in time: resend per its protocol, or give up. */
    private void onTimeout(Request r) {
        if (r != current) {
            return;
        }
        boolean mission = r.kind == Kind.MISSION_CLEAR || r.kind == Kind.MISSION_UPLOAD
                || r.kind == Kind.MISSION_DOWNLOAD;
        int retries = mission ? cfg.missionRetries() : cfg.commandRetries();
        if (r.attempts >= retries) {
            if (r.kind == Kind.MISSION_UPLOAD || r.kind == Kind.MISSION_DOWNLOAD) {
                send(new MissionAck(targetSys, targetComp, MavMissionResult.OPERATION_CANCELLED, MISSION_TYPE_MISSION));
            }
            finish(r, CommandResult.of(CommandResult.Status.TIMEOUT, timeoutReason(r, retries + 1)));
            return;
        }
        r.attempts++;
        LOG.debug("{}: {} timed out in {}, attempt {}", uav, r.name, state, r.attempts + 1);
        switch (state) {
            case COMMAND_WAIT_ACK -> sendCommandLong(r);
            case PARAM_GET_WAIT_VALUE -> send(new ParamRequestRead(targetSys, targetComp, r.paramId, -1));
            case PARAM_SET_WAIT_VALUE -> sendParamSet(r);
            case MISSION_SET_CURRENT_WAIT -> send(new MissionSetCurrent(targetSys, targetComp, r.seq));
            case MISSION_CLEAR_WAIT_ACK -> send(new MissionClearAll(targetSys, targetComp, MISSION_TYPE_MISSION));
            case MISSION_UPLOAD_WAIT_REQUEST -> send(new MissionCount(targetSys, targetComp, r.count,
                    MISSION_TYPE_MISSION));
            case MISSION_UPLOAD_SENDING_ITEMS -> sendItem(r, r.lastSent);
            case MISSION_DOWNLOAD_WAIT_COUNT -> send(new MissionRequestList(targetSys, targetComp,
                    MISSION_TYPE_MISSION));
            case MISSION_DOWNLOAD_WAIT_ITEM -> send(new MissionRequestInt(targetSys, targetComp, r.nextSeq,
                    MISSION_TYPE_MISSION));
            default -> {
                return;
            }
        }
        armTimer(r, mission ? missionTimeoutNanos : commandTimeoutNanos);
    }

    private String timeoutReason(Request r, int attempts) {
        String waited = switch (state) {
            case COMMAND_WAIT_ACK -> "COMMAND_ACK";
            case PARAM_GET_WAIT_VALUE, PARAM_SET_WAIT_VALUE -> "PARAM_VALUE (unknown parameter?)";
            case MISSION_SET_CURRENT_WAIT -> "MISSION_CURRENT " + r.seq;
            case MISSION_CLEAR_WAIT_ACK -> "MISSION_ACK";
            case MISSION_UPLOAD_WAIT_REQUEST -> "MISSION_REQUEST";
            case MISSION_UPLOAD_SENDING_ITEMS -> "MISSION_REQUEST/MISSION_ACK after item " + r.lastSent;
            case MISSION_DOWNLOAD_WAIT_COUNT -> "MISSION_COUNT";
            case MISSION_DOWNLOAD_WAIT_ITEM -> "MISSION_ITEM " + r.nextSeq;
            default -> "an answer";
        };
        return "no " + waited + " for " + r.name + " after " + attempts + " attempts";
    }

    /** Ends the in-flight request and starts the next one. */
    private void finish(Request r, CommandResult result) {
        if (requestTimer != null) {
            requestTimer.cancel();
            requestTimer = null;
        }
        if (current == r) {
            current = null;
            if (state.busy()) {
                setState(ControllerState.IDLE);
            }
        }
        complete(r, result);
        pump();
    }

    private void complete(Request r, CommandResult result) {
        if (result.ok()) {
            if (r.onSuccess != null) {
                r.onSuccess.run();
            }
        } else {
            if (r.onFailure != null) {
                r.onFailure.accept(result);
            }
            if (!r.internal) {
                LOG.info("{}: {} failed: {}", uav, r.name, result);
            } else {
                LOG.debug("{}: {} failed: {}", uav, r.name, result);
            }
        }
        r.future.complete(result);
    }

    // ---- link events ----------------------------------------------------------------------------------

    private void onTick() {
        if (state == ControllerState.CLOSED) {
            return;
        }
        tick = loop.schedule(this::onTick, heartbeatPeriodNanos);
        sendHeartbeat();
        if ((state == ControllerState.IDLE || state.busy())
                && loop.nanoTime() - lastHeartbeat > cfg.heartbeatsToLose() * heartbeatPeriodNanos) {
            double s = (loop.nanoTime() - lastHeartbeat) / 1e9;
            linkLost(String.format(java.util.Locale.ROOT, "no heartbeat for %.1f s", s));
        }
    }

    private void linkDown(String reason) {
        if (state == ControllerState.IDLE || state.busy()) {
            linkLost(reason);
        } else {
            lastLossReason = reason;
        }
    }

    /** Marks the link lost: the request in flight, the queue and every waiter fail at once with LINK_LOST. */
    private void linkLost(String reason) {
        lastLossReason = "link lost: " + reason;
        LOG.warn("{}: {}", uav, lastLossReason);
        setState(ControllerState.LINK_LOST);
        if (!ready.isDone()) {
            ready.completeExceptionally(new IllegalStateException(lastLossReason));
        }
        ready = new CompletableFuture<>();
        if (!linkUp.isDone()) {
            linkUp.completeExceptionally(new IllegalStateException(lastLossReason));
        }
        linkUp = new CompletableFuture<>();
        CommandResult lost = CommandResult.of(CommandResult.Status.LINK_LOST, uav + ": " + lastLossReason);
        failAll(lost);
        for (CopterListener l : listeners) {
            try {
                l.onLinkLost(cfg.uavId(), lastLossReason);
            } catch (RuntimeException e) {
                LOG.warn("{}: listener failed", uav, e);
            }
        }
    }

    private void failAll(CommandResult result) {
        if (requestTimer != null) {
            requestTimer.cancel();
            requestTimer = null;
        }
        Request r = current;
        current = null;
        if (r != null) {
            complete(r, result);
        }
        while ((r = queue.poll()) != null) {
            complete(r, result);
        }
        List<Waiter> ws = new ArrayList<>(waiters);
        waiters.clear();
        for (Waiter w : ws) {
            if (w.timer != null) {
                w.timer.cancel();
            }
            w.future.complete(result);
        }
    }

    private void onFrame(MavlinkFrame f) {
        if (state == ControllerState.CLOSED) {
            return;
        }
        int id = f.msgId();
        if (targetSys == 0) {
            if (id != Heartbeat.ID) {
                return;
            }
            Heartbeat hb = Heartbeat.decode(f.reader());
            if (hb.type() == MavType.GCS || hb.autopilot() == MavAutopilot.INVALID) {
                return;
            }
            targetSys = f.sysId();
            targetComp = f.compId();
        }
        if (f.sysId() != targetSys) {
            return;
        }
        switch (id) {
            case Heartbeat.ID -> {
                if (f.compId() == targetComp) {
                    onHeartbeat(Heartbeat.decode(f.reader()));
                }
            }
            case GlobalPositionInt.ID -> onPosition(GlobalPositionInt.decode(f.reader()));
            case SysStatus.ID -> {
                SysStatus s = SysStatus.decode(f.reader());
                voltage = s.voltageBattery() == 65535 ? Double.NaN : s.voltageBattery() / 1000.0;
                batteryPct = s.batteryRemaining();
                boolean known = (s.onboardControlSensorsEnabled() & Readiness.PREARM_CHECK_BIT) != 0;
                readiness = readiness.withPreArm(known,
                        known && (s.onboardControlSensorsHealth() & Readiness.PREARM_CHECK_BIT) != 0);
                publish();
            }
            case BatteryStatus.ID -> {
                BatteryStatus b = BatteryStatus.decode(f.reader());
                consumedMah = b.currentConsumed();
                if (b.batteryRemaining() >= 0) {
                    batteryPct = b.batteryRemaining();
                }
            }
            case ExtendedSysState.ID -> landedState = ExtendedSysState.decode(f.reader()).landedState();
            case EkfStatusReport.ID -> {
                readiness = readiness.withEkfFlags(EkfStatusReport.decode(f.reader()).flags());
                publish();
            }
            case GpsRawInt.ID -> {
                int fix = GpsRawInt.decode(f.reader()).fixType();
                if (fix != readiness.gpsFixType()) {
                    readiness = readiness.withGpsFix(fix);
                    publish();
                }
            }
            case HomePosition.ID -> {
                HomePosition h = HomePosition.decode(f.reader());
                homeLat = h.latitude() / 1e7;
                homeLon = h.longitude() / 1e7;
                homeAlt = h.altitude() / 1000.0;
                adoptOrigin(homeLat, homeLon);
                publish();
            }
            case MissionCurrent.ID -> onMissionCurrent(MissionCurrent.decode(f.reader()));
            case MissionItemReached.ID -> onItemReached(MissionItemReached.decode(f.reader()).seq());
            case Statustext.ID -> onStatusText(Statustext.decode(f.reader()));
            case CommandAck.ID -> {
                CommandAck a = CommandAck.decode(f.reader());
                if (forUs(a.targetSystem())) {
                    onCommandAck(a);
                }
            }
            case ParamValue.ID -> onParamValue(ParamValue.decode(f.reader()));
            case MissionRequestInt.ID -> {
                MissionRequestInt m = MissionRequestInt.decode(f.reader());
                if (forUs(m.targetSystem()) && m.missionType() == MISSION_TYPE_MISSION) {
                    onMissionRequest(m.seq(), false);
                }
            }
            case MissionRequest.ID -> {
                MissionRequest m = MissionRequest.decode(f.reader());
                if (forUs(m.targetSystem()) && m.missionType() == MISSION_TYPE_MISSION) {
                    onMissionRequest(m.seq(), true);
                }
            }
            case MissionCount.ID -> {
                MissionCount m = MissionCount.decode(f.reader());
                if (forUs(m.targetSystem())) {
                    onMissionCount(m);
                }
            }
            case MissionItemInt.ID -> {
                MissionItemInt m = MissionItemInt.decode(f.reader());
                if (forUs(m.targetSystem())) {
                    onMissionItem(m);
                }
            }
            case org.ardusim.mavlink.messages.MissionItem.ID -> {
                MissionItemInt m = toInt(org.ardusim.mavlink.messages.MissionItem.decode(f.reader()));
                if (forUs(m.targetSystem())) {
                    onMissionItem(m);
                }
            }
            case MissionAck.ID -> {
                MissionAck m = MissionAck.decode(f.reader());
                if (forUs(m.targetSystem())) {
                    onMissionAck(m);
                }
            }
            default -> {
            }
        }
    }

    /** Answers addressed to us, or broadcast (0): another GCS's transfer must not drive ours. */
    private boolean forUs(int targetSystem) {
        return targetSystem == 0 || targetSystem == cfg.gcsSysId();
    }

    private void onHeartbeat(Heartbeat hb) {
        lastHeartbeat = Math.max(1, loop.nanoTime()); // 0 means never
        armed = (hb.baseMode() & MavModeFlag.SAFETY_ARMED) != 0;
        customMode = hb.customMode();
        changeMode(CopterMode.of(hb.customMode()));
        if (state == ControllerState.CONNECTING || state == ControllerState.LINK_LOST) {
            setState(ControllerState.IDLE);
            LOG.info("{}: vehicle {} up on {}", uav, targetSys, link.describe());
            for (CopterListener l : listeners) {
                try {
                    l.onLinkUp(cfg.uavId());
                } catch (RuntimeException e) {
                    LOG.warn("{}: listener failed", uav, e);
                }
            }
            requestStreams();
            linkUp.complete(null);
            maybeReady();
        }
        publish();
        pump();
    }

    private void changeMode(CopterMode m) {
        CopterMode prev = mode;
        if (prev == m && prev != null) {
            return;
        }
        mode = m;
        for (CopterListener l : listeners) {
            try {
                l.onModeChanged(cfg.uavId(), prev, m);
            } catch (RuntimeException e) {
                LOG.warn("{}: listener failed", uav, e);
            }
        }
    }

    private void onPosition(GlobalPositionInt p) {
        lat = p.lat() / 1e7;
        lon = p.lon() / 1e7;
        altAmsl = p.alt() / 1000.0;
        altRel = p.relativeAlt() / 1000.0;
        vn = p.vx() / 100.0;
        ve = p.vy() / 100.0;
        vd = p.vz() / 100.0;
        heading = p.hdg() == 65535 ? Double.NaN : p.hdg() / 100.0;
        positionTime = Math.max(1, loop.nanoTime()); // 0 means never
        adoptOrigin(lat, lon);
        double[] en = new double[2];
        geo.toLocal(lat, lon, en);
        east = en[0];
        north = en[1];
        Geo.toUtm(lat, lon, utm);
        publish();
        maybeReady();
    }

    private void adoptOrigin(double la, double lo) {
        if (Double.isNaN(originLat) && !Double.isNaN(la)) {
            originLat = la;
            originLon = lo;
        }
        if (geo == null && !Double.isNaN(originLat)) {
            geo = new Geo(originLat, originLon);
        }
    }

    private void maybeReady() {
        if (state != ControllerState.LINK_LOST && state != ControllerState.CONNECTING && positionTime != 0
                && !ready.isDone()) {
            ready.complete(null);
        }
    }

    private void onMissionCurrent(MissionCurrent mc) {
        currentWp = mc.seq();
        publish();
        Request r = current;
        if (r != null && state == ControllerState.MISSION_SET_CURRENT_WAIT && mc.seq() == r.seq) {
            finish(r, CommandResult.success("current waypoint " + mc.seq()));
        }
    }

    private void onItemReached(int seq) {
        reachedWp = seq;
        publish();
        for (CopterListener l : listeners) {
            try {
                l.onWaypointReached(cfg.uavId(), seq);
            } catch (RuntimeException e) {
                LOG.warn("{}: listener failed", uav, e);
            }
        }
    }

    private void onStatusText(Statustext s) {
        String text = s.text().trim();
        if (text.startsWith("PreArm:")) {
            readiness = readiness.withPreArmText(text);
            publish();
        }
        texts[(int) (textCount % texts.length)] = text;
        textCount++;
        LOG.debug("{} says: {}", uav, text);
        for (CopterListener l : listeners) {
            try {
                l.onStatusText(cfg.uavId(), s.severity(), text);
            } catch (RuntimeException e) {
                LOG.warn("{}: listener failed", uav, e);
            }
        }
    }

    /** The vehicle's STATUSTEXTs since {@code mark}, joined, or null when none. */
    private String textsSince(long mark) {
        long from = Math.max(mark, textCount - texts.length);
        if (from >= textCount) {
            return null;
        }
        StringBuilder sb = new StringBuilder();
        for (long i = from; i < textCount; i++) {
            if (sb.length() > 0) {
                sb.append("; ");
            }
            sb.append(texts[(int) (i % texts.length)]);
        }
        return sb.toString();
    }

    private void onCommandAck(CommandAck ack) {
        Request r = current;
        if (r == null || state != ControllerState.COMMAND_WAIT_ACK || ack.command() != r.command) {
            return;
        }
        if (ack.result() == MavResult.ACCEPTED) {
            finish(r, CommandResult.success());
            return;
        }
        if (ack.result() == MavResult.IN_PROGRESS) {
            armTimer(r, 3 * commandTimeoutNanos);
            return;
        }
        CommandResult.Status st = switch (ack.result()) {
            case MavResult.TEMPORARILY_REJECTED -> CommandResult.Status.BUSY;
            case MavResult.DENIED -> CommandResult.Status.DENIED;
            case MavResult.UNSUPPORTED -> CommandResult.Status.UNSUPPORTED;
            case MavResult.CANCELLED -> CommandResult.Status.CANCELLED;
            default -> CommandResult.Status.FAILED;
        };
        String why = textsSince(r.textMark);
        if (why == null) {
            why = commandName(r.command) + " " + MavResult.name(ack.result()) + " by " + uav + " (mode "
                    + (mode == null ? customMode : mode) + ")";
        }
        finish(r, CommandResult.of(st, why));
    }

    private void onParamValue(ParamValue pv) {
        String id = pv.paramId().trim();
        paramTypes.put(id, pv.paramType());
        Request r = current;
        if (r == null || !id.equals(r.paramId)) {
            return;
        }
        if (state == ControllerState.PARAM_GET_WAIT_VALUE) {
            r.value = pv.paramValue();
            finish(r, CommandResult.success(id + "=" + pv.paramValue()));
        } else if (state == ControllerState.PARAM_SET_WAIT_VALUE) {
            r.value = pv.paramValue();
            float want = r.paramValue;
            if (Math.abs(pv.paramValue() - want) <= 1e-5f * Math.max(1f, Math.abs(want))) {
                finish(r, CommandResult.success(id + "=" + pv.paramValue()));
            } else {
                String why = textsSince(r.textMark);
                finish(r, CommandResult.of(CommandResult.Status.FAILED, "vehicle kept " + id + "=" + pv.paramValue()
                        + " (asked " + want + ")" + (why == null ? "" : ": " + why)));
            }
        }
    }

    private void onMissionRequest(int seq, boolean legacy) {
        Request r = current;
        if (r == null || (state != ControllerState.MISSION_UPLOAD_WAIT_REQUEST
                && state != ControllerState.MISSION_UPLOAD_SENDING_ITEMS)) {
            return;
        }
        if (seq < 0 || seq >= r.count) {
            send(new MissionAck(targetSys, targetComp, MavMissionResult.OPERATION_CANCELLED, MISSION_TYPE_MISSION));
            finish(r, CommandResult.of(CommandResult.Status.FAILED, "vehicle requested item " + seq + " of a "
                    + r.count + "-item mission"));
            return;
        }
        setState(ControllerState.MISSION_UPLOAD_SENDING_ITEMS);
        r.legacyItems = legacy;
        r.highestRequested = Math.max(r.highestRequested, seq);
        r.attempts = 0;
        sendItem(r, seq);
        armTimer(r, missionTimeoutNanos);
    }

    private void sendItem(Request r, int seq) {
        if (seq < 0) {
            return;
        }
        r.lastSent = seq;
        MissionItem it = r.items.get(seq);
        int cur = seq == 0 ? 1 : 0;
        if (r.legacyItems) {
            send(new org.ardusim.mavlink.messages.MissionItem(targetSys, targetComp, seq, it.frame(), it.command(),
                    cur, it.autoContinue() ? 1 : 0, (float) it.param1(), (float) it.param2(), (float) it.param3(),
                    (float) it.param4(), (float) it.latDeg(), (float) it.lonDeg(), (float) it.altM(),
                    MISSION_TYPE_MISSION));
        } else {
            send(new MissionItemInt(targetSys, targetComp, seq, intFrame(it.frame()), it.command(), cur,
                    it.autoContinue() ? 1 : 0, (float) it.param1(), (float) it.param2(), (float) it.param3(),
                    (float) it.param4(), it.latE7(), it.lonE7(), (float) it.altM(), MISSION_TYPE_MISSION));
        }
    }

    private static int intFrame(int frame) {
        return switch (frame) {
            case MavFrame.GLOBAL -> MavFrame.GLOBAL_INT;
            case MavFrame.GLOBAL_RELATIVE_ALT -> MavFrame.GLOBAL_RELATIVE_ALT_INT;
            case MavFrame.GLOBAL_TERRAIN_ALT -> MavFrame.GLOBAL_TERRAIN_ALT_INT;
            default -> frame;
        };
    }

    private static int plainFrame(int frame) {
        return switch (frame) {
            case MavFrame.GLOBAL_INT -> MavFrame.GLOBAL;
            case MavFrame.GLOBAL_RELATIVE_ALT_INT -> MavFrame.GLOBAL_RELATIVE_ALT;
            case MavFrame.GLOBAL_TERRAIN_ALT_INT -> MavFrame.GLOBAL_TERRAIN_ALT;
            default -> frame;
        };
    }

    private static MissionItemInt toInt(org.ardusim.mavlink.messages.MissionItem m) {
        return new MissionItemInt(m.targetSystem(), m.targetComponent(), m.seq(), intFrame(m.frame()), m.command(),
                m.current(), m.autocontinue(), m.param1(), m.param2(), m.param3(), m.param4(),
                (int) Math.round(m.x() * 1e7), (int) Math.round(m.y() * 1e7), m.z(), m.missionType());
    }

    private void onMissionAck(MissionAck ack) {
        Request r = current;
        if (r == null || ack.missionType() != MISSION_TYPE_MISSION) {
            return;
        }
        boolean upload = state == ControllerState.MISSION_UPLOAD_WAIT_REQUEST
                || state == ControllerState.MISSION_UPLOAD_SENDING_ITEMS;
        boolean clear = state == ControllerState.MISSION_CLEAR_WAIT_ACK;
        boolean download = state == ControllerState.MISSION_DOWNLOAD_WAIT_COUNT
                || state == ControllerState.MISSION_DOWNLOAD_WAIT_ITEM;
        if (!upload && !clear && !download) {
            return;
        }
        if (ack.type() == MavMissionResult.ACCEPTED && (clear || upload)) {
            if (upload && r.count > 0 && r.highestRequested < r.count - 1) {
                finish(r, CommandResult.of(CommandResult.Status.FAILED, "vehicle accepted the mission after item "
                        + r.highestRequested + " of " + r.count));
            } else {
                finish(r, CommandResult.success(clear ? "mission cleared" : r.count + " items sent"));
            }
            return;
        }
        if (ack.type() == MavMissionResult.ACCEPTED) {
            return;
        }
        CommandResult.Status st = switch (ack.type()) {
            case MavMissionResult.DENIED -> CommandResult.Status.DENIED;
            case MavMissionResult.UNSUPPORTED, MavMissionResult.UNSUPPORTED_FRAME -> CommandResult.Status.UNSUPPORTED;
            case MavMissionResult.OPERATION_CANCELLED -> CommandResult.Status.CANCELLED;
            default -> CommandResult.Status.FAILED;
        };
        String why = textsSince(r.textMark);
        String item = upload && r.lastSent >= 0 ? " at item " + r.lastSent : "";
        finish(r, CommandResult.of(st, "mission rejected: " + MavMissionResult.name(ack.type()) + item
                + (why == null ? "" : " (" + why + ")")));
    }

    private void onMissionCount(MissionCount mc) {
        Request r = current;
        if (r == null || state != ControllerState.MISSION_DOWNLOAD_WAIT_COUNT
                || mc.missionType() != MISSION_TYPE_MISSION) {
            return;
        }
        r.count = mc.count();
        r.received = new MissionItem[r.count];
        if (r.count == 0) {
            send(new MissionAck(targetSys, targetComp, MavMissionResult.ACCEPTED, MISSION_TYPE_MISSION));
            finish(r, CommandResult.success("empty mission"));
            return;
        }
        r.nextSeq = 0;
        r.attempts = 0;
        setState(ControllerState.MISSION_DOWNLOAD_WAIT_ITEM);
        send(new MissionRequestInt(targetSys, targetComp, 0, MISSION_TYPE_MISSION));
        armTimer(r, missionTimeoutNanos);
    }

    private void onMissionItem(MissionItemInt m) {
        Request r = current;
        if (r == null || state != ControllerState.MISSION_DOWNLOAD_WAIT_ITEM || m.seq() != r.nextSeq
                || m.missionType() != MISSION_TYPE_MISSION) {
            return;
        }
        r.received[m.seq()] = new MissionItem(m.command(), plainFrame(m.frame()), m.param1(), m.param2(), m.param3(),
                m.param4(), m.x() / 1e7, m.y() / 1e7, m.z(), m.autocontinue() != 0);
        r.nextSeq++;
        r.attempts = 0;
        if (r.nextSeq == r.count) {
            send(new MissionAck(targetSys, targetComp, MavMissionResult.ACCEPTED, MISSION_TYPE_MISSION));
            finish(r, CommandResult.success(r.count + " items received"));
        } else {
            send(new MissionRequestInt(targetSys, targetComp, r.nextSeq, MISSION_TYPE_MISSION));
            armTimer(r, missionTimeoutNanos);
        }
    }

    // ---- sending ----------------------------------------------------------------------------------------

    private void send(MavlinkMessage m) {
        if (!link.isConnected()) {
            return;
        }
        int n = encoder.encode(m, false, tx, 0);
        link.send(tx, 0, n);
    }

    private void sendHeartbeat() {
        send(new Heartbeat(MavType.GCS, MavAutopilot.INVALID, 0, 0, MavState.ACTIVE, 3));
    }

    private void sendCommandLong(Request r) {
        float[] p = r.params;
        send(new CommandLong(targetSys, targetComp, r.command, Math.min(255, r.attempts), p[0], p[1], p[2], p[3], p[4],
                p[5], p[6]));
    }

    private void sendParamSet(Request r) {
        Integer type = paramTypes.get(r.paramId);
        send(new ParamSet(targetSys, targetComp, r.paramId, r.paramValue, type == null ? MavParamType.REAL32 : type));
    }

    /** Streams we need: SET_MESSAGE_INTERVAL each; REQUEST_DATA_STREAM once if the vehicle does not know it. */
    private void requestStreams() {
        streamFallbackSent = false;
        int posUs = cfg.positionIntervalMs() * 1000;
        int[][] wanted = {{GlobalPositionInt.ID, posUs}, {SysStatus.ID, 1_000_000}, {BatteryStatus.ID, 1_000_000},
            {ExtendedSysState.ID, 1_000_000}, {MissionCurrent.ID, 1_000_000}, {GpsRawInt.ID, 1_000_000},
            {EkfStatusReport.ID, 1_000_000}};
        for (int[] w : wanted) {
            Request r = commandRequest("SET_MESSAGE_INTERVAL " + w[0], MavCmd.SET_MESSAGE_INTERVAL, w[0], w[1]);
            r.internal = true;
            r.onFailure = res -> streamFallback();
            queue.add(r);
        }
        Request home = commandRequest("REQUEST_MESSAGE HOME_POSITION", MavCmd.REQUEST_MESSAGE, HOME_POSITION_ID);
        home.internal = true;
        queue.add(home);
    }

    private void streamFallback() {
        if (streamFallbackSent) {
            return;
        }
        streamFallbackSent = true;
        int posHz = Math.max(1, 1000 / Math.max(1, cfg.positionIntervalMs()));
        send(new RequestDataStream(targetSys, targetComp, MavDataStream.POSITION, posHz, 1));
        send(new RequestDataStream(targetSys, targetComp, MavDataStream.EXTENDED_STATUS, 1, 1));
        send(new RequestDataStream(targetSys, targetComp, MavDataStream.EXTRA1, 1, 1));
        send(new RequestDataStream(targetSys, targetComp, MavDataStream.EXTRA3, 1, 1));
    }

    // ---- telemetry ----------------------------------------------------------------------------------------

    private void publish() {
        boolean up = state == ControllerState.IDLE || state.busy();
        boolean flying = switch (landedState) {
            case MavLandedState.IN_AIR, MavLandedState.TAKEOFF, MavLandedState.LANDING -> true;
            case MavLandedState.ON_GROUND -> false;
            default -> armed && altRel > 0.3;
        };
        double gs = Math.hypot(vn, ve);
        Telemetry t = new Telemetry(cfg.uavId(), state, up, lat, lon, altAmsl, altRel, east, north, utm[0], utm[1],
                (int) utm[2], vn, ve, vd, gs, heading, mode, customMode, armed, flying, voltage, batteryPct,
                consumedMah, currentWp, reachedWp, homeLat, homeLon, homeAlt, lastHeartbeat, positionTime, readiness);
        snapshot = t;
        if (!waiters.isEmpty()) {
            checkWaiters(t);
        }
    }

    private void checkWaiters(Telemetry t) {
        for (int i = waiters.size() - 1; i >= 0; i--) {
            Waiter w = waiters.get(i);
            CommandResult res = null;
            if (w.done.test(t)) {
                res = CommandResult.success(w.what);
            } else if (w.abort != null) {
                String why = w.abort.apply(t);
                if (why != null) {
                    res = CommandResult.of(CommandResult.Status.FAILED, w.what + ": " + why);
                }
            }
            if (res != null) {
                waiters.remove(i);
                if (w.timer != null) {
                    w.timer.cancel();
                }
                if (!res.ok()) {
                    LOG.info("{}: {}", uav, res);
                }
                w.future.complete(res);
            }
        }
    }

    private CompletableFuture<CommandResult> addWaiter(Predicate<Telemetry> done, Function<Telemetry, String> abort,
                                                       Duration timeout, String what) {
        CompletableFuture<CommandResult> f = new CompletableFuture<>();
        loop.execute(() -> {
            if (!(state == ControllerState.IDLE || state.busy())) {
                f.complete(CommandResult.of(state == ControllerState.CLOSED ? CommandResult.Status.CANCELLED
                        : CommandResult.Status.LINK_LOST, uav + ": " + lastLossReason));
                return;
            }
            Waiter w = new Waiter(done, abort, f, what);
            if (done.test(snapshot)) {
                f.complete(CommandResult.success(what));
                return;
            }
            waiters.add(w);
            w.timer = loop.schedule(() -> {
                if (waiters.remove(w)) {
                    CommandResult res = CommandResult.of(CommandResult.Status.TIMEOUT, what + " not reached in "
                            + timeout.toMillis() / 1000.0 + " s");
                    LOG.info("{}: {}", uav, res);
                    f.complete(res);
                }
            }, timeout.toNanos());
        });
        return f;
    }

    // ---- Copter API -------------------------------------------------------------------------------------

    @Override
    public int uavId() {
        return cfg.uavId();
    }

    @Override
    public Telemetry telemetry() {
        return snapshot;
    }

    @Override
    public ControllerState state() {
        return state;
    }

    @Override
    public void addListener(CopterListener listener) {
        listeners.add(listener);
    }

    @Override
    public void removeListener(CopterListener listener) {
        listeners.remove(listener);
    }

    /**
     * Moves the origin of local metres (telemetry's {@code localEastM/localNorthM}) to {@code latDeg, lonDeg}: a
     * real UAV learns its swarm's common origin only when the companion's setup arrives. Completes once the
     * telemetry snapshot is in the new frame.
     */
    public CompletableFuture<Void> setOriginAsync(double latDeg, double lonDeg) {
        CompletableFuture<Void> done = new CompletableFuture<>();
        loop.execute(() -> {
            originLat = latDeg;
            originLon = lonDeg;
            geo = new Geo(latDeg, lonDeg);
            if (positionTime != 0) {
                double[] en = new double[2];
                geo.toLocal(lat, lon, en);
                east = en[0];
                north = en[1];
                publish();
            }
            done.complete(null);
        });
        return done;
    }

    @Override
    public CompletableFuture<Void> readyAsync() {
        return ready;
    }

    @Override
    public CompletableFuture<Void> linkUpAsync() {
        return linkUp;
    }

    /** The link this Controller drives. */
    public Link link() {
        return link;
    }

    private Request commandRequest(String name, int command, float... params) {
        Request r = new Request(Kind.COMMAND, name);
        r.command = command;
        r.params = Arrays.copyOf(params, 7);
        return r;
    }

    private CompletableFuture<CommandResult> invalid(String why) {
        LOG.info("{}: invalid request: {}", uav, why);
        return CompletableFuture.completedFuture(CommandResult.of(CommandResult.Status.INVALID, why));
    }

    private Supplier<CommandResult> requireGuided(String what) {
        return () -> mode == CopterMode.GUIDED ? null : CommandResult.of(CommandResult.Status.DENIED,
                what + " needs GUIDED mode, " + uav + " is in " + (mode == null ? "mode " + customMode : mode));
    }

    private CompletableFuture<CommandResult> run(Request r) {
        submit(r);
        return r.future;
    }

    @Override
    public CompletableFuture<CommandResult> setParamAsync(String name, double value) {
        if (name == null || name.isBlank() || name.length() > 16) {
            return invalid("parameter name must have 1 to 16 characters: " + name);
        }
        Request r = new Request(Kind.PARAM_SET, "setParam " + name);
        r.paramId = name.trim();
        r.paramValue = (float) value;
        return run(r);
    }

    @Override
    public CompletableFuture<ParamResult> getParamAsync(String name) {
        if (name == null || name.isBlank() || name.length() > 16) {
            return CompletableFuture.completedFuture(new ParamResult(CommandResult.of(CommandResult.Status.INVALID,
                    "parameter name must have 1 to 16 characters: " + name), String.valueOf(name), Double.NaN));
        }
        Request r = new Request(Kind.PARAM_GET, "getParam " + name);
        r.paramId = name.trim();
        return run(r).thenApply(res -> new ParamResult(res, r.paramId, res.ok() ? r.value : Double.NaN));
    }

    @Override
    public CompletableFuture<CommandResult> setModeAsync(CopterMode m) {
        if (m == null) {
            return invalid("mode is null");
        }
        Request r = commandRequest("setMode " + m, MavCmd.DO_SET_MODE, MavModeFlag.CUSTOM_MODE_ENABLED, m.number());
        r.onSuccess = () -> {
            changeMode(m);
            customMode = m.number();
            publish();
        };
        return run(r);
    }

    @Override
    public CompletableFuture<CommandResult> armAsync() {
        Request r = commandRequest("arm", MavCmd.COMPONENT_ARM_DISARM, 1);
        r.onSuccess = () -> {
            armed = true;
            publish();
        };
        return run(r);
    }

    @Override
    public CompletableFuture<CommandResult> disarmAsync() {
        Request r = commandRequest("disarm", MavCmd.COMPONENT_ARM_DISARM, 0);
        r.onSuccess = () -> {
            armed = false;
            publish();
        };
        return run(r);
    }

    /** Take-off tolerance of the issue: 1 m up to 20 m, 5 % up to 50 m, 2.5 m above. */
    static double takeOffToleranceM(double altitudeM) {
        if (altitudeM <= 20) {
            return 1.0;
        }
        return altitudeM <= 50 ? 0.05 * altitudeM : 2.5;
    }

    @Override
    public CompletableFuture<CommandResult> takeOffAsync(double altitudeRelM) {
        if (!(altitudeRelM > 0) || altitudeRelM > 10_000) {
            return invalid("take-off altitude must be positive metres: " + altitudeRelM);
        }
        Request r = commandRequest("takeOff " + altitudeRelM + " m", MavCmd.NAV_TAKEOFF, 0, 0, 0, 0, 0, 0,
                (float) altitudeRelM);
        double target = altitudeRelM - takeOffToleranceM(altitudeRelM);
        String what = String.format(java.util.Locale.ROOT, "take-off to %.1f m", altitudeRelM);
        return run(r).thenCompose(res -> !res.ok() ? CompletableFuture.completedFuture(res)
                : addWaiter(t -> t.altitudeRelM() >= target, t -> t.mode() != CopterMode.GUIDED
                        ? "mode changed to " + t.mode() : !t.armed() ? "disarmed" : null, cfg.motionTimeout(), what));
    }

    @Override
    public CompletableFuture<CommandResult> setSpeedAsync(double speedMps) {
        if (!(speedMps > 0) || speedMps > 100) {
            return invalid("speed must be in (0, 100] m/s: " + speedMps);
        }
        return run(commandRequest("setSpeed " + speedMps, MavCmd.DO_CHANGE_SPEED, 1, (float) speedMps, -1, 0));
    }

    @Override
    public CompletableFuture<CommandResult> setCurrentWaypointAsync(int seq) {
        if (seq < 0 || seq > 65535) {
            return invalid("waypoint seq out of range: " + seq);
        }
        Request r = new Request(Kind.SET_CURRENT, "setCurrentWaypoint " + seq);
        r.seq = seq;
        return run(r);
    }

    @Override
    public CompletableFuture<CommandResult> moveToAsync(double latitudeDeg, double longitudeDeg, double altitudeRelM,
                                                        boolean untilReached) {
        if (!(Math.abs(latitudeDeg) <= 90) || !(Math.abs(longitudeDeg) <= 180) || Double.isNaN(altitudeRelM)) {
            return invalid("bad target " + latitudeDeg + ", " + longitudeDeg + ", " + altitudeRelM);
        }
        String what = String.format(java.util.Locale.ROOT, "moveTo %.7f,%.7f,%.1fm", latitudeDeg, longitudeDeg,
                altitudeRelM);
        Request r = new Request(Kind.NO_ACK, what);
        r.messages = new MavlinkMessage[1];
        Supplier<CommandResult> guided = requireGuided("moveTo");
        r.precheck = () -> {
            CommandResult bad = guided.get();
            if (bad == null) {
                r.messages[0] = new SetPositionTargetGlobalInt(0, targetSys, targetComp,
                        MavFrame.GLOBAL_RELATIVE_ALT_INT, TYPE_MASK_POSITION_ONLY, (int) Math.round(latitudeDeg * 1e7),
                        (int) Math.round(longitudeDeg * 1e7), (float) altitudeRelM, 0, 0, 0, 0, 0, 0, 0, 0);
            }
            return bad;
        };
        CompletableFuture<CommandResult> sent = run(r);
        if (!untilReached) {
            return sent;
        }
        return sent.thenCompose(res -> !res.ok() ? CompletableFuture.completedFuture(res)
                : addWaiter(t -> Geo.distanceM(t.latitudeDeg(), t.longitudeDeg(), latitudeDeg, longitudeDeg) < 1.5
                        && Math.abs(t.altitudeRelM() - altitudeRelM) < 1.0,
                        t -> t.mode() != CopterMode.GUIDED ? "mode changed to " + t.mode() : null,
                        cfg.motionTimeout(), what));
    }

    @Override
    public CompletableFuture<CommandResult> moveVelocityAsync(double northMps, double eastMps, double downMps) {
        if (Double.isNaN(northMps) || Double.isNaN(eastMps) || Double.isNaN(downMps)) {
            return invalid("velocity has NaN");
        }
        Request r = new Request(Kind.NO_ACK, "moveVelocity");
        r.messages = new MavlinkMessage[1];
        Supplier<CommandResult> guided = requireGuided("moveVelocity");
        r.precheck = () -> {
            CommandResult bad = guided.get();
            if (bad == null) {
                r.messages[0] = new SetPositionTargetLocalNed(0, targetSys, targetComp, MavFrame.LOCAL_NED,
                        TYPE_MASK_VELOCITY_ONLY, 0, 0, 0, (float) northMps, (float) eastMps, (float) downMps, 0, 0, 0,
                        0, 0);
            }
            return bad;
        };
        return run(r);
    }

    @Override
    public CompletableFuture<CommandResult> clearMissionAsync() {
        return run(new Request(Kind.MISSION_CLEAR, "clearMission"));
    }

    @Override
    public CompletableFuture<CommandResult> landAsync() {
        return setModeAsync(CopterMode.LAND);
    }

    @Override
    public CompletableFuture<CommandResult> returnToLaunchAsync() {
        return setModeAsync(CopterMode.RTL);
    }

    @Override
    public CompletableFuture<CommandResult> setHomeAsync(double latitudeDeg, double longitudeDeg,
                                                         double altitudeAmslM) {
        Request r = commandRequest("setHome", MavCmd.DO_SET_HOME, 0, 0, 0, 0, (float) latitudeDeg,
                (float) longitudeDeg, (float) altitudeAmslM);
        r.onSuccess = () -> {
            homeLat = latitudeDeg;
            homeLon = longitudeDeg;
            homeAlt = altitudeAmslM;
            publish();
        };
        return run(r);
    }

    @Override
    public CompletableFuture<CommandResult> setHomeHereAsync() {
        Request r = commandRequest("setHomeHere", MavCmd.DO_SET_HOME, 1);
        r.onSuccess = () -> send(new CommandLong(targetSys, targetComp, MavCmd.REQUEST_MESSAGE, 0, HOME_POSITION_ID,
                0, 0, 0, 0, 0, 0));
        return run(r);
    }

    @Override
    public CompletableFuture<CommandResult> commandAsync(int command, float... params) {
        if (params.length > 7) {
            return invalid("COMMAND_LONG has 7 params, got " + params.length);
        }
        return run(commandRequest(commandName(command), command, params));
    }

    @Override
    public CompletableFuture<CommandResult> setThrottleAsync(int pwm) {
        return overrideRcAsync(RC_IGNORE, RC_IGNORE, pwm);
    }

    @Override
    public CompletableFuture<CommandResult> overrideRcAsync(int... channelsPwm) {
        if (channelsPwm.length == 0 || channelsPwm.length > 8) {
            return invalid("RC override takes 1 to 8 channels");
        }
        for (int v : channelsPwm) {
            if (v != 0 && v != RC_IGNORE && (v < 800 || v > 2200)) {
                return invalid("RC value " + v + " outside 800..2200 (0 release, 65535 ignore)");
            }
        }
        int[] ch = new int[8];
        Arrays.fill(ch, RC_IGNORE);
        System.arraycopy(channelsPwm, 0, ch, 0, channelsPwm.length);
        Request r = new Request(Kind.NO_ACK, "overrideRc " + Arrays.toString(channelsPwm));
        r.messages = new MavlinkMessage[1];
        r.precheck = () -> {
            rcOverride = ch;
            r.messages[0] = rcMessage(ch);
            if (rcTimer == null) {
                rcTimer = loop.schedule(this::refreshRc, cfg.rcRefresh().toNanos());
            }
            return null;
        };
        return run(r);
    }

    private RcChannelsOverride rcMessage(int[] c) {
        return new RcChannelsOverride(targetSys, targetComp, c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], 0, 0, 0,
                0, 0, 0, 0, 0, 0, 0);
    }

    private void refreshRc() {
        rcTimer = null;
        if (rcOverride == null || state == ControllerState.CLOSED) {
            return;
        }
        send(rcMessage(rcOverride));
        rcTimer = loop.schedule(this::refreshRc, cfg.rcRefresh().toNanos());
    }

    @Override
    public CompletableFuture<CommandResult> releaseRcAsync() {
        Request r = new Request(Kind.NO_ACK, "releaseRc");
        r.messages = new MavlinkMessage[1];
        r.precheck = () -> {
            rcOverride = null;
            if (rcTimer != null) {
                rcTimer.cancel();
                rcTimer = null;
            }
            r.messages[0] = rcMessage(new int[8]);
            return null;
        };
        return run(r);
    }

    @Override
    public CompletableFuture<CommandResult> sendMissionAsync(List<MissionItem> items) {
        if (items == null || items.size() > 65535 || items.stream().anyMatch(java.util.Objects::isNull)) {
            return invalid("mission must be a list of at most 65535 non-null items");
        }
        Request r = new Request(Kind.MISSION_UPLOAD, "sendMission (" + items.size() + " items)");
        r.items = List.copyOf(items);
        return run(r);
    }

    @Override
    public CompletableFuture<MissionResult> getMissionAsync() {
        Request r = new Request(Kind.MISSION_DOWNLOAD, "getMission");
        return run(r).thenApply(res -> new MissionResult(res, res.ok() && r.received != null
                ? Arrays.asList(r.received) : List.of()));
    }

    @Override
    public CompletableFuture<CommandResult> waitUntilAsync(Predicate<Telemetry> condition, Duration timeout,
                                                           String what) {
        return addWaiter(condition, null, timeout, what);
    }

    /**
     * Closes for good: pending requests complete CANCELLED, timers stop, the link closes. Waits (up to 5 s)
     * for the loop to have done it unless called on the loop.
     */
    @Override
    public void close() {
        CompletableFuture<Void> done = new CompletableFuture<>();
        Runnable r = () -> {
            try {
                if (state != ControllerState.CLOSED) {
                    setState(ControllerState.CLOSED);
                    failAll(CommandResult.of(CommandResult.Status.CANCELLED, uav + " controller closed"));
                    for (Cancellable c : new Cancellable[] {tick, rcTimer}) {
                        if (c != null) {
                            c.cancel();
                        }
                    }
                    ready.completeExceptionally(new IllegalStateException(uav + " controller closed"));
                    linkUp.completeExceptionally(new IllegalStateException(uav + " controller closed"));
                    link.close();
                }
            } finally {
                done.complete(null);
            }
        };
        if (loop.inLoop() || loop.isShutdown()) {
            r.run();
            return;
        }
        loop.execute(r);
        try {
            done.get(5, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } catch (ExecutionException | TimeoutException e) {
            LOG.warn("{}: close did not complete on the loop", uav);
            link.close();
        }
    }

    @Override
    public String toString() {
        return uav + " [" + state + "] on " + link.describe();
    }

    // ---- names ------------------------------------------------------------------------------------------

    static String commandName(int command) {
        String n = COMMAND_NAMES.get(command);
        return n != null ? n : "MAV_CMD " + command;
    }

    private static Map<Integer, String> commandNames() {
        Map<Integer, String> m = new HashMap<>();
        for (Field f : MavCmd.class.getFields()) {
            if (Modifier.isStatic(f.getModifiers()) && f.getType() == int.class) {
                try {
                    m.put(f.getInt(null), f.getName());
                } catch (IllegalAccessException e) {
                    throw new IllegalStateException(e);
                }
            }
        }
        return Map.copyOf(m);
    }
}
