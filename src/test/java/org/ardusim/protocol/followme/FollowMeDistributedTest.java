package org.ardusim.protocol.followme;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import com.google.gson.JsonObject;
import java.lang.reflect.Proxy;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.locks.LockSupport;
import java.util.function.BooleanSupplier;
import org.ardusim.copter.Controller;
import org.ardusim.copter.ControllerConfig;
import org.ardusim.copter.Copter;
import org.ardusim.copter.Telemetry;
import org.ardusim.link.NioLoop;
import org.ardusim.link.TcpClientLink;
import org.ardusim.mission.MissionOptions;
import org.ardusim.mission.geo.GeoPoint;
import org.ardusim.protocol.Clock;
import org.ardusim.protocol.ExperimentInfo;
import org.ardusim.protocol.ProtocolThreads;
import org.ardusim.protocol.UavContext;
import org.ardusim.radio.UdpRadio;
import org.ardusim.radio.UdpRadioConfig;
import org.ardusim.time.ExperimentClock;
import org.ardusim.vehicle.Fleet;
import org.ardusim.vehicle.FleetConfig;
import org.ardusim.vehicle.Home;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * Follow-me as on real UAVs: one {@link FollowMeProtocol} instance per UAV, each with a context for its own UAV
 * only (its own Controller to an embedded vehicle over TCP, its own {@link ProtocolThreads}) and a real UDP radio
 * on the loopback broadcast address 127.255.255.255 (nothing leaves the machine). Radio ids are not the swarm
 * indices, as on real UAVs whose ids come from their MAC addresses.
 */
class FollowMeDistributedTest {
    private static final int N = 4;
    private static final double SPEEDUP = 5;   // the followers steer at 5 Hz: 25 wall Hz on a loaded machine
    private static final Duration WAIT = Duration.ofSeconds(120);

    private InetAddress broadcast;
    private int port;
    private final List<AutoCloseable> open = new ArrayList<>();

    @BeforeEach
    void freeLoopbackPort() throws Exception {
        broadcast = InetAddress.getByName("127.255.255.255");
        try (DatagramSocket probe = new DatagramSocket(0, InetAddress.getLoopbackAddress())) {
            port = probe.getLocalPort();
        }
    }

    @AfterEach
    void closeAll() throws Exception {
        for (int k = open.size() - 1; k >= 0; k--) {
            open.get(k).close();
        }
    }

    private <T extends AutoCloseable> T opened(T c) {
        open.add(c);
        return c;
    }

    private UdpRadio radio(int radioId) {
        return opened(new UdpRadio(UdpRadioConfig.of(radioId, broadcast).withPort(port)));
    }

    private static JsonObject options() {
        JsonObject o = new JsonObject();
        o.addProperty("formation", "matrix");
        o.addProperty("spacingM", 10);
        o.addProperty("squareM", 35);
        return o;
    }

    @Test
    @Timeout(240)
    void oneInstancePerUavTakesOffWaveByWaveOverUdpKeepsTheFormationAndLands() throws Exception {
        // on a line eastward 10 m apart; the matrix slots are right of, behind and right-behind the master
        List<Home> homes = FleetConfig.line(Home.DEFAULT, N, 10);
        List<GeoPoint> ground = homes.stream().map(h -> GeoPoint.of(h.latDeg(), h.lonDeg())).toList();
        ExperimentClock experiment = ExperimentClock.scaled(SPEEDUP);   // the vehicles', the loop's, the protocols'
        Fleet fleet = opened(Fleet.start(FleetConfig.of(N).withBasePort(0).withGpsLockDelayS(0.5).withHomes(homes),
                experiment));
        NioLoop loop = opened(new NioLoop("test-followme-link", experiment));
        ExperimentInfo info = new ExperimentInfo(N, Home.DEFAULT.latDeg(), Home.DEFAULT.lonDeg(), List.of(),
                MissionOptions.defaults(), 1, SPEEDUP, ground);
        Clock clock = Clock.of(experiment);
        List<FollowMeProtocol> protocols = new ArrayList<>();
        List<ProtocolThreads> threads = new ArrayList<>();
        List<Controller> controllers = new ArrayList<>();
        List<UavContext> contexts = new ArrayList<>();
        for (int i = 0; i < N; i++) {
            Controller c = opened(new Controller(TcpClientLink.localhost(loop, fleet.port(i)),
                    ControllerConfig.defaults(i).withOrigin(Home.DEFAULT.latDeg(), Home.DEFAULT.lonDeg())).start());
            assertThat(c.awaitReady(Duration.ofSeconds(20))).as("UAV %d ready", i).isTrue();
            FollowMeProtocol p = new FollowMeProtocol();
            p.configure(options());
            p.initialize(info);
            ProtocolThreads t = new ProtocolThreads();
            protocols.add(p);
            threads.add(t);
            controllers.add(c);
            contexts.add(new UavContext(FollowMeProtocol.NAME, i, N, c, radio(100 + i), clock, Optional.empty(), t));
        }
        int[] wave = protocols.get(0).waveOfUav();
        for (FollowMeProtocol p : protocols) {
            assertThat(p.waveOfUav()).as("the same plan in every instance").isEqualTo(wave);
        }
        assertThat(List.of(wave[1], wave[2], wave[3]).stream().distinct().count())
                .as("followers in more than one wave: %s", java.util.Arrays.toString(wave)).isGreaterThan(1);

        // what the vehicles did, independently of what the protocol says: when each first armed
        Map<Integer, Double> armedAtS = new ConcurrentHashMap<>();
        Thread watcher = new Thread(() -> {
            while (!Thread.currentThread().isInterrupted()) {
                for (int i = 0; i < N; i++) {
                    if (controllers.get(i).telemetry().armed()) {
                        armedAtS.putIfAbsent(i, clock.nowS());
                    }
                }
                LockSupport.parkNanos(2_000_000);
            }
        }, "test-armed-watcher");
        watcher.start();
        ExecutorService setups = Executors.newFixedThreadPool(N);
        try {
            List<Future<?>> done = new ArrayList<>();
            for (int i = 0; i < N; i++) {
                int id = i;
                done.add(setups.submit(() -> {
                    protocols.get(id).setup(contexts.get(id));
                    return null;
                }));
            }
            for (Future<?> f : done) {
                f.get(WAIT.toSeconds(), TimeUnit.SECONDS);
            }
        } finally {
            setups.shutdownNow();
            watcher.interrupt();
            watcher.join();
        }

        // the master first; each follower only after the master and the earlier waves were in their slots
        List<FollowMeProtocol.TakeOffRecord> rec = new ArrayList<>();
        for (int i = 0; i < N; i++) {
            assertThat(protocols.get(i).uavsHere()).containsExactly(i);
            assertThat(protocols.get(i).phase(i)).contains(FollowMeProtocol.Phase.IN_FORMATION);
            rec.add(protocols.get(i).takeOff(i).orElseThrow());
            for (int j = 0; j < N; j++) {
                if (j != i) {
                    assertThat(protocols.get(i).phase(j)).as("instance %d knows no phase of UAV %d", i, j).isEmpty();
                }
            }
        }
        assertThat(armedAtS).containsOnlyKeys(0, 1, 2, 3);
        for (int f = 1; f < N; f++) {
            assertThat(armedAtS.get(f)).as("UAV %d armed after the master was up", f)
                    .isGreaterThan(rec.get(0).inSlotS());
            for (int p = 1; p < N; p++) {
                if (wave[p] < wave[f]) {
                    FollowMeProtocol.TakeOffRecord r = rec.get(f);
                    assertThat(r.heardInSlotS()).as("UAV %d heard UAV %d in its slot", f, p).containsKey(p);
                    assertThat(r.heardInSlotS().get(p)).as("heard after UAV %d got there", p)
                            .isGreaterThanOrEqualTo(rec.get(p).inSlotS());
                    assertThat(r.takeOffS()).isGreaterThanOrEqualTo(r.heardInSlotS().get(p));
                    assertThat(armedAtS.get(f)).as("UAV %d (wave %d) armed after UAV %d (wave %d) was in its slot",
                            f, wave[f], p, wave[p]).isGreaterThan(rec.get(p).inSlotS());
                }
            }
        }

        for (int i = 0; i < N; i++) {
            protocols.get(i).start(contexts.get(i));
        }
        for (int i = 0; i < N; i++) {
            FollowMeProtocol p = protocols.get(i);
            await("instance " + i + " finished", p::isFinished);
        }

        for (int i = 0; i < N; i++) {
            FollowMeProtocol p = protocols.get(i);
            assertThat(p.failure()).as(p.resultsText()).isEmpty();
            assertThat(p.phase(i)).contains(FollowMeProtocol.Phase.DONE);
            Telemetry t = controllers.get(i).telemetry();
            assertThat(t.armed()).as("UAV %d disarmed", i).isFalse();
            assertThat(t.altitudeRelM()).as("UAV %d on the ground", i).isLessThan(1);
            assertThat(threads.get(i).stopAll(Duration.ofSeconds(5))).as("instance %d's threads", i).isEmpty();
            assertThat(threads.get(i).allEnded()).isTrue();
            assertThat(threads.get(i).failures()).isEmpty();
        }
        // the formation, as each follower's own instance measured it: a 35 m square turns every 7 s, and each
        // turn swings the slots round the master by up to 20 m; the follower, accelerating as ArduCopter's
        // jerk-limited controllers let it, trails its swung slot by up to 30-32 m at a turn (means 6-10 m); a
        // follower that lost the master would end some 50 m away. On the first leg every follower settles in its
        // slot (some 20 samples within 1 m)
        for (int f = 1; f < N; f++) {
            int id = f;
            FormationErrors e = protocols.get(f).errors();
            String text = protocols.get(f).resultsText();
            List<FormationErrors.Sample> counted = e.samples().stream().filter(e::counts).toList();
            assertThat(counted).as(text).hasSizeGreaterThan(50).allMatch(s -> s.uav() == id);
            assertThat(counted.stream().filter(s -> s.errorM() < 1).count())
                    .as("UAV %d: 2 s or more within 1 m of its slot while the master flies: %s", f, text)
                    .isGreaterThanOrEqualTo(10);
            assertThat(e.maxM(f)).as("UAV %d never lost the master (a follower left where it was would end up"
                    + " some 50 m from its slot): %s", f, text).isLessThan(40);
            assertThat(e.meanM(f)).as(text).isLessThan(15);
            assertThat(text).contains("UAV " + f + ": mean").doesNotContain("UAV " + (f % (N - 1) + 1) + ": mean");
        }
        assertThat(protocols.get(0).resultsText()).contains("master route of 4 points")
                .contains("measured by the followers (none ran here)");
        assertThat(protocols.get(1).resultsText()).contains("master route flown by UAV 0");
    }

    @Test
    @Timeout(60)
    void aFollowerStaysOnTheGroundAndFailsItsSetupWhenTheMasterReportsAFailedTakeOff() throws Exception {
        List<GeoPoint> ground = FleetConfig.line(Home.DEFAULT, 2, 10).stream()
                .map(h -> GeoPoint.of(h.latDeg(), h.lonDeg())).toList();
        ExperimentInfo info = new ExperimentInfo(2, Home.DEFAULT.latDeg(), Home.DEFAULT.lonDeg(), List.of(),
                MissionOptions.defaults(), 1, SPEEDUP, ground);
        FollowMeProtocol follower = new FollowMeProtocol();
        follower.configure(options());
        follower.initialize(info);
        // the master's own instance, for the plan fingerprint it would send
        FollowMeProtocol masterView = new FollowMeProtocol();
        masterView.configure(options());
        masterView.initialize(info);
        List<String> calls = new CopyOnWriteArrayList<>();
        Copter untouched = (Copter) Proxy.newProxyInstance(Copter.class.getClassLoader(), new Class<?>[] {Copter.class},
                (proxy, m, args) -> {
                    calls.add(m.getName());
                    throw new AssertionError("the follower must not command its vehicle: " + m.getName());
                });
        ProtocolThreads t = new ProtocolThreads();
        UdpRadio fake = radio(7);
        UavContext ctx = new UavContext(FollowMeProtocol.NAME, 1, 2, untouched, radio(8),
                Clock.of(ExperimentClock.scaled(SPEEDUP)), Optional.empty(), t);
        ExecutorService setup = Executors.newSingleThreadExecutor();
        try {
            Future<?> f = setup.submit(() -> {
                follower.setup(ctx);
                return null;
            });
            int planId = masterView.planId();
            int seq = 0;
            while (!f.isDone()) {   // the master's instance, reporting its failed take-off over and over
                fake.send(new SetupMessage(SetupMessage.Status.FAILED, 0, 2, 0, seq++, planId).encode());
                LockSupport.parkNanos(20_000_000);
            }
            assertThatThrownBy(f::get).hasRootCauseInstanceOf(IllegalStateException.class)
                    .hasMessageContaining("UAV 1: not taking off: UAV(s) [0] reported a failed take-off");
        } finally {
            setup.shutdownNow();
        }
        assertThat(calls).isEmpty();
        assertThat(follower.phase(1)).contains(FollowMeProtocol.Phase.FAILED);
        assertThat(follower.failure()).hasValueSatisfying(s -> assertThat(s).contains("not taking off"));
        assertThat(follower.isFinished()).isTrue();
        assertThat(t.stopAll(Duration.ofSeconds(5))).isEmpty();
    }

    private static void await(String what, BooleanSupplier condition) {
        long deadline = System.nanoTime() + WAIT.toNanos();
        while (!condition.getAsBoolean()) {
            assertThat(System.nanoTime()).as("%s within %s", what, WAIT).isLessThan(deadline);
            LockSupport.parkNanos(10_000_000);
        }
    }
}
