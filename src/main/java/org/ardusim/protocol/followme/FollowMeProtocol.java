package org.ardusim.protocol.followme;

import com.google.gson.JsonObject;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.atomic.AtomicReference;
import java.util.concurrent.atomic.AtomicReferenceArray;
import org.ardusim.copter.CommandResult;
import org.ardusim.copter.Copter;
import org.ardusim.copter.Telemetry;
import org.ardusim.mavlink.CopterMode;
import org.ardusim.mission.geo.EnuPoint;
import org.ardusim.mission.geo.GeoPoint;
import org.ardusim.mission.geo.LocalFrame;
import org.ardusim.protocol.Clock;
import org.ardusim.protocol.ExperimentInfo;
import org.ardusim.protocol.Protocol;
import org.ardusim.protocol.ProtocolOptions;
import org.ardusim.protocol.StartPosition;
import org.ardusim.protocol.UavContext;
import org.ardusim.protocol.formation.Formation;
import org.ardusim.protocol.formation.SafeTakeOff;
import org.ardusim.protocol.formation.Slot;

/**
 * Follow-me: UAV 0 is the master. Setup: a safe take-off — the master climbs first, then the followers in the
 * waves of a {@link SafeTakeOff} plan (Hungarian assignment of ground positions to formation slots), each wave
 * flying straight to its slots once the previous one is there. Test: the master flies its route in GUIDED
 * (UAV 0's mission if the experiment has one, else the {@code path} CSV, else a {@code squareM} square) and
 * broadcasts its position, heading and velocity {@code broadcastHz} times a second; each follower steers by
 * velocity toward its slot (master position, extrapolated by its velocity to now, plus the slot turned by the
 * master's heading), feeding the master's velocity forward. When the master has flown its route it broadcasts
 * LAND and everyone lands. A follower that hears nothing for {@code masterTimeoutS} holds its position, and lands
 * after {@code holdS} more seconds of silence.
 */
public final class FollowMeProtocol implements Protocol {
    public static final String NAME = "followme";
    private static final Set<String> KNOWN = Set.of("formation", "spacingM", "altitudeM", "broadcastHz",
            "masterTimeoutS", "holdS", "squareM", "path", "speedMps", "seed", "masterSilentAfterS");
    private static final double GAIN_PER_S = 0.8;
    private static final double MAX_SPEED_MPS = 20;

    /** Where one UAV is. */
    public enum Phase { WAITING, TAKING_OFF, IN_FORMATION, FLYING_ROUTE, FOLLOWING, HOLDING, LANDING, DONE, FAILED }

    private Formation formation = Formation.LINE;
    private double spacingM = 10;
    private double altitudeM = 10;
    private double broadcastHz = 5;
    private double masterTimeoutS = 3;
    private double holdS = 5;
    private double squareM = 100;
    private double speedMps = 5;
    private String csvPath = "";
    private long seed = 0;
    private boolean seedSet;
    private double masterSilentAfterS = 0;
    private final java.util.concurrent.atomic.AtomicInteger silenceLandings = new java.util.concurrent.atomic.AtomicInteger();

    private int uavCount;
    private LocalFrame frame;
    private List<Slot> slots;
    private int[] slotOfUav;
    private int[] waveOfUav;
    private CountDownLatch[] waveDone;
    private CountDownLatch masterUp;
    private List<GeoPoint> route = List.of();
    private AtomicReferenceArray<Phase> phase = new AtomicReferenceArray<>(0);
    private final List<String> failures = new CopyOnWriteArrayList<>();
    private FormationErrors errors;
    private GeoPoint masterGround;
    private final AtomicReference<MasterMessage> lastSent = new AtomicReference<>();

    @Override
    public String name() {
        return NAME;
    }

    @Override
    public void configure(JsonObject options) {
        ProtocolOptions o = new ProtocolOptions(options, KNOWN);
        formation = Formation.parse(o.string("formation", "line"));
        spacingM = o.number("spacingM", 10, 2, 1000);
        altitudeM = o.number("altitudeM", 10, 2, 500);
        broadcastHz = o.number("broadcastHz", 5, 0.2, 50);
        masterTimeoutS = o.number("masterTimeoutS", 3, 0.1, 600);
        holdS = o.number("holdS", 5, 0, 3600);
        squareM = o.number("squareM", 100, 10, 100_000);
        speedMps = o.number("speedMps", 5, 0.5, 15);
        csvPath = o.string("path", "");
        masterSilentAfterS = o.number("masterSilentAfterS", 0, 0, 1e6);
        if (options != null && options.has("seed")) {
            seed = (long) o.number("seed", 0, Long.MIN_VALUE, Long.MAX_VALUE);
            seedSet = true;
        }
        if (!csvPath.isEmpty() && !Files.isRegularFile(Path.of(csvPath))) {
            throw new IllegalArgumentException("path: no file " + Path.of(csvPath).toAbsolutePath());
        }
    }

    @Override
    public List<StartPosition> startPositions(ExperimentInfo info) {
        return StartPosition.lineEast(info.originLatDeg(), info.originLonDeg(), info.uavCount(), spacingM);
    }

    @Override
    public void initialize(ExperimentInfo info) {
        uavCount = info.uavCount();
        frame = new LocalFrame(GeoPoint.of(info.originLatDeg(), info.originLonDeg()));
        if (!seedSet) {
            seed = info.seed();
        }
        slots = formation.slots(uavCount, spacingM, seed);
        List<GeoPoint> ground = new ArrayList<>();
        if (!info.missions().isEmpty()) {
            for (int i = 0; i < uavCount; i++) {
                ground.add(info.mission(i).map(m -> m.takeoffPoint())
                        .orElseThrow(() -> new IllegalArgumentException("followme: with missions, one per UAV")));
            }
        } else {
            for (StartPosition s : startPositions(info)) {
                ground.add(GeoPoint.of(s.latDeg(), s.lonDeg()));
            }
        }
        List<SafeTakeOff.Point> g = new ArrayList<>();
        for (GeoPoint p : ground) {
            EnuPoint e = frame.toEnu(p);
            g.add(new SafeTakeOff.Point(e.eastM(), e.northM()));
        }
        List<SafeTakeOff.Point> t = new ArrayList<>();
        for (Slot s : slots) {   // around the master's ground position, facing north
            t.add(new SafeTakeOff.Point(g.get(0).eastM() + s.east(0), g.get(0).northM() + s.north(0)));
        }
        int[] pinned = new int[uavCount];
        Arrays.fill(pinned, -1);
        pinned[0] = 0;
        SafeTakeOff.Plan plan = SafeTakeOff.plan(g, t, spacingM / 2, pinned);
        slotOfUav = plan.targetOfUav();
        waveOfUav = plan.waveOfUav();
        waveDone = new CountDownLatch[plan.waves().size()];
        for (int k = 0; k < waveDone.length; k++) {
            waveDone[k] = new CountDownLatch(plan.waves().get(k).size());
        }
        masterUp = new CountDownLatch(1);
        masterGround = ground.get(0);
        route = route(info, ground.get(0));
        phase = new AtomicReferenceArray<>(uavCount);
        for (int i = 0; i < uavCount; i++) {
            phase.set(i, Phase.WAITING);
        }
        errors = new FormationErrors(uavCount);
    }

    private List<GeoPoint> route(ExperimentInfo info, GeoPoint start) {
        if (info.mission(0).isPresent()) {
            List<GeoPoint> p = info.mission(0).get().path();
            return List.copyOf(p.subList(1, p.size()));
        }
        if (!csvPath.isEmpty()) {
            try {
                return RouteCsv.read(Path.of(csvPath), 10);
            } catch (IOException e) {
                throw new IllegalArgumentException("path: " + e.getMessage());
            }
        }
        EnuPoint s = frame.toEnu(start);
        double[][] corners = {{0, squareM}, {squareM, squareM}, {squareM, 0}, {0, 0}};
        List<GeoPoint> out = new ArrayList<>();
        for (double[] c : corners) {
            out.add(frame.toGeo(s.eastM() + c[0], s.northM() + c[1], 0));
        }
        return out;
    }

    /** The slot index of each UAV (0 for the master). */
    public int[] slotOfUav() {
        return slotOfUav.clone();
    }

    public Phase phase(int id) {
        return phase.get(id);
    }

    @Override
    public boolean hasSetup() {
        return true;
    }

    @Override
    public void setup(UavContext uav) throws InterruptedException {
        int id = uav.uavId();
        Copter c = uav.copter();
        if (id == 0) {
            try {
                phase.set(0, Phase.TAKING_OFF);
                requireOk(uav, takeOff(c, uav.clock(), true), "take-off");
                phase.set(0, Phase.IN_FORMATION);
                uav.log().info("UAV 0 (master): at {} m", altitudeM);
            } finally {
                masterUp.countDown();
                waveDone[waveOfUav[0]].countDown();   // the master is in the plan too (pinned to slot 0)
            }
            return;
        }
        int wave = waveOfUav[id];
        masterUp.await();
        if (wave > 0) {
            waveDone[wave - 1].await();
        }
        try {
            phase.set(id, Phase.TAKING_OFF);
            requireOk(uav, takeOff(c, uav.clock(), false), "take-off");
            Slot s = slots.get(slotOfUav[id]);
            GeoPoint target = slotPosition(groundOfMaster(), 0, s);
            uav.log().info("UAV {}: take-off wave {} done, to slot {}", id, wave, slotOfUav[id]);
            requireOk(uav, c.moveTo(target.latDeg(), target.lonDeg(), altitudeM, true), "move to slot");
            phase.set(id, Phase.IN_FORMATION);
            uav.log().info("UAV {}: in slot {}", id, slotOfUav[id]);
        } finally {
            waveDone[wave].countDown();
        }
    }

    private GeoPoint groundOfMaster() {
        return masterGround;
    }

    /** The master flies at speedMps; followers may go twice as fast, to catch up on the outside of turns. */
    private CommandResult takeOff(Copter c, Clock clock, boolean master) throws InterruptedException {
        long end = clock.nanoTime() + Duration.ofSeconds(60).toNanos();
        CommandResult r;
        while (true) {   // the position estimate may still be settling right after UAVS_CONFIGURED
            r = c.setMode(CopterMode.GUIDED);
            if (r.ok()) {
                r = c.arm();
            }
            if (r.ok() || clock.nanoTime() > end || Thread.currentThread().isInterrupted()) {
                break;
            }
            clock.sleep(Duration.ofMillis(500));
        }
        if (r.ok()) {
            r = c.takeOff(altitudeM);
        }
        if (r.ok()) {
            r = c.setSpeed(master ? speedMps : 2 * speedMps);
        }
        return r;
    }

    private void requireOk(UavContext uav, CommandResult r, String what) {
        if (!r.ok()) {
            phase.set(uav.uavId(), Phase.FAILED);
            String why = "UAV " + uav.uavId() + ": " + what + ": " + r;
            failures.add(why);
            throw new IllegalStateException(why);
        }
    }

    /** Where slot {@code s} is when the master is at {@code master} heading {@code headingDeg}. */
    private GeoPoint slotPosition(GeoPoint master, double headingDeg, Slot s) {
        EnuPoint m = frame.toEnu(master);
        return frame.toGeo(m.eastM() + s.east(headingDeg), m.northM() + s.north(headingDeg), 0);
    }

    @Override
    public void start(UavContext uav) {
        if (uav.uavId() == 0) {
            uav.startThread("master", () -> master(uav));
        } else {
            AtomicReference<Heard> last = new AtomicReference<>();
            uav.startThread("listener", () -> listen(uav, last));
            uav.startThread("follower", () -> follow(uav, last));
        }
    }

    private record Heard(MasterMessage msg, long atNanos) {
    }

    private void master(UavContext uav) {
        Copter c = uav.copter();
        Clock clock = uav.clock();
        long periodNanos = (long) (1e9 / broadcastHz);
        long talkStart = clock.nanoTime();
        Thread talker = uav.startThread("master-talker", () -> {
            int seq = 0;
            long next = clock.nanoTime();
            try {
                while (!Thread.currentThread().isInterrupted()) {
                    Telemetry t = c.telemetry();
                    MasterMessage.Type type = phase.get(0) == Phase.LANDING || phase.get(0) == Phase.DONE
                            ? MasterMessage.Type.LAND : MasterMessage.Type.POSITION;
                    boolean silenced = masterSilentAfterS > 0 && clock.nanoTime() - talkStart > masterSilentAfterS * 1e9;
                    if (t.hasPosition() && !silenced) {
                        MasterMessage m = new MasterMessage(type, seq++, t.latitudeDeg(), t.longitudeDeg(),
                                t.altitudeRelM(), t.headingDeg(), t.velocityNorthMps(), t.velocityEastMps());
                        lastSent.set(m);
                        uav.radio().send(m.encode());
                    }
                    next += periodNanos;
                    clock.sleepUntil(next);
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            } catch (RuntimeException e) {
                if (!Thread.currentThread().isInterrupted()) {
                    throw e;
                }
            }
        });
        try {
            // followers need a moment at their slots with the master broadcasting before it moves off
            clock.sleep(Duration.ofSeconds(2));
            phase.set(0, Phase.FLYING_ROUTE);
            for (int k = 0; k < route.size(); k++) {
                GeoPoint p = route.get(k);
                // through intermediate points without stopping: the next one once within a second of flight
                double acceptM = k == route.size() - 1 ? 1.5 : Math.max(2, speedMps);
                CommandResult r = c.moveTo(p.latDeg(), p.lonDeg(), altitudeM, false);
                if (r.ok()) {
                    r = c.waitUntil(t -> t.hasPosition()
                            && GeoPoint.of(t.latitudeDeg(), t.longitudeDeg()).horizontalDistanceM(p) < acceptM,
                            Duration.ofHours(1), "route point " + k + " reached");
                }
                if (!r.ok()) {
                    failures.add("UAV 0: route: " + r);
                    break;
                }
            }
            phase.set(0, Phase.LANDING);
            clock.sleep(Duration.ofMillis((long) (3000 / broadcastHz) + 200));   // a few LAND messages first
            if (c.land().ok() && c.waitUntil(t -> !t.armed(), Duration.ofMinutes(5), "disarmed").ok()) {
                phase.set(0, Phase.DONE);
            } else if (!Thread.currentThread().isInterrupted()) {
                phase.set(0, Phase.FAILED);
                failures.add("UAV 0: landing failed");
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        talker.interrupt();
    }

    private static void listen(UavContext uav, AtomicReference<Heard> last) {
        try {
            while (!Thread.currentThread().isInterrupted()) {
                byte[] f = uav.radio().receive();
                Optional<MasterMessage> m = MasterMessage.decode(f);
                m.ifPresent(msg -> last.set(new Heard(msg, uav.clock().nanoTime())));
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } catch (RuntimeException e) {
            // radio closed at the end of the experiment
        }
    }

    private void follow(UavContext uav, AtomicReference<Heard> lastHeard) {
        int id = uav.uavId();
        Copter c = uav.copter();
        Clock clock = uav.clock();
        Slot slot = slots.get(slotOfUav[id]);
        long periodNanos = (long) (1e9 / Math.max(broadcastHz, 5));
        long startNanos = clock.nanoTime();
        long silentSince = startNanos;
        boolean holding = false;
        phase.set(id, Phase.FOLLOWING);
        try {
            long next = clock.nanoTime();
            while (!Thread.currentThread().isInterrupted()) {
                long now = clock.nanoTime();
                Heard h = lastHeard.get();
                if (h != null && h.msg().type() == MasterMessage.Type.LAND) {
                    break;
                }
                if (h != null) {
                    silentSince = h.atNanos();
                }
                double silentS = (now - silentSince) / 1e9;
                if (h == null && silentS <= masterTimeoutS) {
                    next += periodNanos;   // the master's first message is on its way
                    clock.sleepUntil(next);
                    continue;
                }
                if (h == null || silentS > masterTimeoutS) {
                    if (!holding) {
                        holding = true;
                        phase.set(id, Phase.HOLDING);
                        uav.log().warn("UAV {}: no message from the master for {} s: holding", id,
                                String.format(Locale.ROOT, "%.1f", silentS));
                        Telemetry t = c.telemetry();
                        c.moveTo(t.latitudeDeg(), t.longitudeDeg(), altitudeM, false);
                    }
                    if (silentS > masterTimeoutS + holdS) {
                        uav.log().warn("UAV {}: the master is still silent: landing", id);
                        silenceLandings.incrementAndGet();
                        break;
                    }
                } else {
                    if (holding) {
                        holding = false;
                        phase.set(id, Phase.FOLLOWING);
                    }
                    steer(uav, c, slot, h, now, startNanos);
                }
                next += periodNanos;
                clock.sleepUntil(next);
            }
            phase.set(id, Phase.LANDING);
            if (c.land().ok() && c.waitUntil(t -> !t.armed(), Duration.ofMinutes(5), "disarmed").ok()) {
                phase.set(id, Phase.DONE);
            } else if (!Thread.currentThread().isInterrupted()) {
                phase.set(id, Phase.FAILED);
                failures.add("UAV " + id + ": landing failed");
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private void steer(UavContext uav, Copter c, Slot slot, Heard h, long now, long startNanos) {
        MasterMessage m = h.msg();
        double ageS = (now - h.atNanos()) / 1e9;
        EnuPoint mp = frame.toEnu(GeoPoint.of(m.latDeg(), m.lonDeg()));
        double mEast = mp.eastM() + m.velocityEastMps() * ageS;
        double mNorth = mp.northM() + m.velocityNorthMps() * ageS;
        double targetE = mEast + slot.east(m.headingDeg());
        double targetN = mNorth + slot.north(m.headingDeg());
        Telemetry t = c.telemetry();
        if (!t.hasPosition()) {
            return;
        }
        EnuPoint me = frame.toEnu(GeoPoint.of(t.latitudeDeg(), t.longitudeDeg()));
        double dE = targetE - me.eastM();
        double dN = targetN - me.northM();
        double errorM = Math.hypot(dE, dN);
        errors.add(uav.uavId(), (now - startNanos) / 1e9, errorM, phase.get(0) == Phase.FLYING_ROUTE);
        double vE = m.velocityEastMps() + GAIN_PER_S * dE;
        double vN = m.velocityNorthMps() + GAIN_PER_S * dN;
        double v = Math.hypot(vE, vN);
        if (v > MAX_SPEED_MPS) {
            vE *= MAX_SPEED_MPS / v;
            vN *= MAX_SPEED_MPS / v;
        }
        double vDown = -GAIN_PER_S * (altitudeM - t.altitudeRelM());
        c.moveVelocity(vN, vE, Math.max(-3, Math.min(3, vDown)));
    }

    /** The formation's slots around the master's last broadcast position. */
    @Override
    public Optional<org.ardusim.protocol.MapDrawing> mapDrawing() {
        return Optional.of(canvas -> {
            MasterMessage m = lastSent.get();
            List<Slot> s = slots;
            if (m == null || s == null) {
                return;
            }
            GeoPoint master = GeoPoint.of(m.latDeg(), m.lonDeg());
            for (int k = 1; k < s.size(); k++) {
                GeoPoint p = slotPosition(master, m.headingDeg(), s.get(k));
                canvas.circle(p.latDeg(), p.lonDeg(), 1.5, 0x1565C0);
            }
        });
    }

    @Override
    public boolean isFinished() {
        if (uavCount == 0) {
            return false;
        }
        for (int i = 0; i < uavCount; i++) {
            Phase p = phase.get(i);
            if (p != Phase.DONE && p != Phase.FAILED) {
                return false;
            }
        }
        return true;
    }

    /** The formation errors recorded so far. */
    public FormationErrors errors() {
        return errors;
    }

    @Override
    public String resultsText() {
        if (errors == null) {
            return "followme did not start";
        }
        StringBuilder b = new StringBuilder(String.format(Locale.ROOT,
                "followme: %s formation, spacing %.1f m, %d followers, master route of %d points, %.1f Hz broadcast",
                formation.name().toLowerCase(Locale.ROOT), spacingM, uavCount - 1, route.size(), broadcastHz));
        b.append('\n').append(errors.text());
        if (silenceLandings.get() > 0) {
            b.append('\n').append(silenceLandings.get()).append(" followers landed after the master went silent");
        }
        for (String f : failures) {
            b.append('\n').append(f);
        }
        return b.toString();
    }

    @Override
    public void writeResults(Path folder) throws IOException {
        if (errors != null) {
            errors.write(folder.resolve("formation.csv"));
        }
    }
}
