package org.ardusim.experiment.remote;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.io.UncheckedIOException;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.OptionalInt;
import java.util.Random;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.Function;
import java.util.function.Supplier;
import org.ardusim.experiment.Emergency;
import org.ardusim.experiment.Swarm;
import org.ardusim.experiment.remote.ControlWire.CommandMessage;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * A companion station and UAV endpoints on the loopback interface, sharing one free port (SO_REUSEADDR) and sending
 * to the loopback broadcast address 127.255.255.255: nothing leaves the machine. Raw datagrams come from a plain
 * socket, as another program's would.
 */
@Timeout(value = 60, unit = TimeUnit.SECONDS)
class ControlChannelTest {
    private static final Duration WAIT = Duration.ofSeconds(10);
    private static final ControlKey KEY = ControlKey.fromPassphrase("field test");

    private InetAddress broadcast;
    private int port;
    private final List<AutoCloseable> open = new ArrayList<>();

    /** A UAV: its endpoint, the status it reports and the emergencies its handler got. */
    private static final class Uav {
        final int id;
        final List<Emergency> emergencies = new CopyOnWriteArrayList<>();
        UavControlEndpoint endpoint;

        Uav(int id) {
            this.id = id;
        }

        UavStatus status() {
            return new UavStatus(id, "WAITING_SETUP", 39.48 + id * 1e-4, -0.34 - id * 1e-4, 0.5, 90, 0, "LOITER",
                    false, 80 + id, 12.1, "follow-me", "", 0, 0, "");
        }

        String handle(Emergency e) {
            emergencies.add(e);
            return "UAV " + id + ": " + e + " sent";
        }
    }

    @BeforeEach
    void findAFreePort() throws Exception {
        broadcast = InetAddress.getByName("127.255.255.255");
        try (DatagramSocket probe = new DatagramSocket(0, InetAddress.getLoopbackAddress())) {
            port = probe.getLocalPort();
        }
    }

    @AfterEach
    void closeEverything() throws Exception {
        for (AutoCloseable c : open) {
            c.close();
        }
    }

    private ControlConfig config() {
        return new ControlConfig(broadcast, port, null, KEY);
    }

    private CompanionStation station() {
        CompanionStation s = new CompanionStation(config());
        open.add(s);
        return s;
    }

    private UavControlEndpoint endpoint(int id, Supplier<UavStatus> status, Function<Emergency, String> handler) {
        UavControlEndpoint e = new UavControlEndpoint(id, config(), status, handler);
        open.add(e);
        return e;
    }

    private Uav uav(int id) {
        Uav u = new Uav(id);
        u.endpoint = endpoint(id, u::status, u::handle);
        return u;
    }

    private static void awaitHeard(CompanionStation s, int... ids) {
        Await.until("the station hears UAVs " + Arrays.toString(ids), () -> s.uavs().stream()
                .map(h -> h.status().uavId()).toList().equals(Arrays.stream(ids).boxed().toList()));
    }

    private static Optional<UavStatus> heard(CompanionStation s, int id) {
        return s.uavs().stream().map(HeardUav::status).filter(st -> st.uavId() == id).findFirst();
    }

    /** Sends {@code datagram} to the port from a socket of its own, as another program would. */
    private void sendRaw(byte[]... datagrams) throws Exception {
        try (DatagramSocket raw = new DatagramSocket(0, InetAddress.getLoopbackAddress())) {
            raw.setBroadcast(true);
            for (byte[] d : datagrams) {
                raw.send(new DatagramPacket(d, d.length, broadcast, port));
            }
        }
    }

    private static byte[] command(ControlKey key, long session, long seq, int target, ControlCommand c,
            Swarm swarm) {
        return ControlWire.encodeCommand(new CommandMessage(session, seq, target, c, Optional.ofNullable(swarm)),
                key);
    }

    private static CompletableFuture<Optional<Swarm>> awaitSetupAsync(UavControlEndpoint e, CountDownLatch stop) {
        return CompletableFuture.supplyAsync(() -> {
            try {
                return e.awaitSetup(stop);
            } catch (InterruptedException ex) {
                throw new IllegalStateException(ex);
            }
        }, runnable -> new Thread(runnable, "test-await").start());
    }

    private static CompletableFuture<Boolean> awaitStartAsync(UavControlEndpoint e, CountDownLatch stop) {
        return CompletableFuture.supplyAsync(() -> {
            try {
                return e.awaitStart(stop);
            } catch (InterruptedException ex) {
                throw new IllegalStateException(ex);
            }
        }, runnable -> new Thread(runnable, "test-await").start());
    }

    @Test
    void theStationHearsThreeUavsWithTheirStatuses() {
        CompanionStation station = station();
        List<Uav> uavs = List.of(uav(12), uav(3), uav(7));

        awaitHeard(station, 3, 7, 12);

        for (Uav u : uavs) {
            HeardUav h = station.uavs().stream().filter(x -> x.status().uavId() == u.id).findFirst().orElseThrow();
            UavStatus s = h.status();
            assertThat(s.state()).isEqualTo("WAITING_SETUP");
            assertThat(s.mode()).isEqualTo("LOITER");
            assertThat(s.latDeg()).isCloseTo(u.status().latDeg(), within(1e-7));
            assertThat(s.lonDeg()).isCloseTo(u.status().lonDeg(), within(1e-7));
            assertThat(s.batteryPercent()).isEqualTo(80 + u.id);
            assertThat(s.ackSeq()).isZero();
            assertThat(h.from().isLoopbackAddress()).isTrue();
            assertThat(h.secondsSinceSeen(System.nanoTime())).isBetween(0.0, 5.0);
        }
        assertThat(station.version()).isGreaterThanOrEqualTo(3);
        long v = station.version();
        Await.until("the next beacon arrives", () -> station.version() > v);
    }

    @Test
    void setupToAllGivesEveryUavTheSortedSwarmThenStartStartsThem() throws Exception {
        CompanionStation station = station();
        List<Uav> uavs = List.of(uav(12), uav(3), uav(7));
        awaitHeard(station, 3, 7, 12);
        CountDownLatch stop = new CountDownLatch(1);
        List<CompletableFuture<Optional<Swarm>>> setups = uavs.stream()
                .map(u -> awaitSetupAsync(u.endpoint, stop)).toList();

        CommandTicket setup = station.send(ControlCommand.SETUP, OptionalInt.empty());

        assertThat(setup.awaitComplete(WAIT)).isTrue();
        assertThat(setup.command()).isEqualTo(ControlCommand.SETUP);
        assertThat(setup.seq()).isEqualTo(1);
        assertThat(setup.targets()).containsExactly(3, 7, 12);
        assertThat(setup.acknowledged()).containsExactly(Map.entry(3, "setup accepted: member 1 of 3"),
                Map.entry(7, "setup accepted: member 2 of 3"), Map.entry(12, "setup accepted: member 3 of 3"));
        for (CompletableFuture<Optional<Swarm>> f : setups) {
            Swarm swarm = f.get(10, TimeUnit.SECONDS).orElseThrow();
            assertThat(swarm.members()).extracting(Swarm.Member::id).containsExactly(3, 7, 12);
            assertThat(swarm.members().get(1).latDeg()).isCloseTo(39.48 + 7e-4, within(1e-7));
            assertThat(swarm.members().get(2).lonDeg()).isCloseTo(-0.34 - 12e-4, within(1e-7));
        }

        List<CompletableFuture<Boolean>> starts = uavs.stream().map(u -> awaitStartAsync(u.endpoint, stop)).toList();
        CommandTicket start = station.send(ControlCommand.START, OptionalInt.empty());

        assertThat(start.awaitComplete(WAIT)).isTrue();
        assertThat(start.seq()).isEqualTo(2);
        assertThat(start.acknowledged()).containsOnlyKeys(3, 7, 12).containsValue("start accepted")
                .allSatisfy((id, text) -> assertThat(text).isEqualTo("start accepted"));
        for (CompletableFuture<Boolean> f : starts) {
            assertThat(f.get(10, TimeUnit.SECONDS)).isTrue();
        }
        Await.until("UAV 3 reports the START acknowledgement",
                () -> heard(station, 3).map(s -> s.ackSeq() == 2 && s.ackSession() == station.session()).orElse(false));
        assertThat(heard(station, 3).orElseThrow().ackText()).isEqualTo("start accepted");
        assertThat(uavs).allSatisfy(u -> assertThat(u.emergencies).isEmpty());
        // their own looped-back datagrams and each other's beacons are no foreign datagrams
        assertThat(station.rejectedDatagrams()).isZero();
        assertThat(uavs).allSatisfy(u -> assertThat(u.endpoint.rejectedDatagrams()).isZero());
    }

    @Test
    void aSecondSetupOrStartIsRefusedButAcknowledged() throws Exception {
        CompanionStation station = station();
        uav(3);
        awaitHeard(station, 3);
        assertThat(station.send(ControlCommand.SETUP, OptionalInt.empty()).awaitComplete(WAIT)).isTrue();

        CommandTicket again = station.send(ControlCommand.SETUP, OptionalInt.of(3));
        assertThat(again.awaitComplete(WAIT)).isTrue();
        assertThat(again.acknowledged()).containsExactly(Map.entry(3, "refused: setup already done"));

        assertThat(station.send(ControlCommand.START, OptionalInt.empty()).awaitComplete(WAIT)).isTrue();
        CommandTicket start2 = station.send(ControlCommand.START, OptionalInt.empty());
        assertThat(start2.awaitComplete(WAIT)).isTrue();
        assertThat(start2.acknowledged()).containsExactly(Map.entry(3, "refused: already started"));
    }

    @Test
    void aTargetedLandReachesOnlyItsUavAndIsAcknowledgedWithTheHandlersText() throws Exception {
        CompanionStation station = station();
        Uav u3 = uav(3);
        Uav u7 = uav(7);
        Uav u12 = uav(12);
        awaitHeard(station, 3, 7, 12);

        CommandTicket land = station.send(ControlCommand.LAND, OptionalInt.of(7));

        assertThat(land.awaitComplete(WAIT)).isTrue();
        assertThat(land.targets()).containsExactly(7);
        assertThat(land.acknowledged()).containsExactly(Map.entry(7, "UAV 7: LAND sent"));
        assertThat(u7.emergencies).containsExactly(Emergency.LAND);

        // the RTL to all, broadcast after the LAND, reached every UAV: so did the LAND, and UAVs 3 and 12 ignored it
        CommandTicket rtl = station.send(ControlCommand.RTL, OptionalInt.empty());
        assertThat(rtl.awaitComplete(WAIT)).isTrue();
        assertThat(u3.emergencies).containsExactly(Emergency.RTL);
        assertThat(u12.emergencies).containsExactly(Emergency.RTL);
        assertThat(u7.emergencies).containsExactly(Emergency.LAND, Emergency.RTL);
        assertThat(rtl.acknowledged()).containsEntry(12, "UAV 12: RTL sent");
    }

    @Test
    void emergenciesNeedNoSetupAndAFailingHandlerIsAcknowledgedAsFailed() throws Exception {
        CompanionStation station = station();
        endpoint(4, new Uav(4)::status, e -> {
            throw new IllegalStateException("no link to the flight controller");
        });
        awaitHeard(station, 4);

        CommandTicket t = station.send(ControlCommand.RECOVER_CONTROL, OptionalInt.of(4));

        assertThat(t.awaitComplete(WAIT)).isTrue();
        assertThat(t.acknowledged()).containsExactly(Map.entry(4, "failed: no link to the flight controller"));
    }

    @Test
    void aCommandDeliveredTwiceIsActedOnOnceAndAcknowledgedTwice() throws Exception {
        CompanionStation station = station();
        Uav u = uav(7);
        awaitHeard(station, 7);
        byte[] land = command(KEY, 99, 1, 7, ControlCommand.LAND, null);

        sendRaw(land, land);

        Await.until("UAV 7 saw the resend", () -> u.endpoint.repeatedCommands() == 1);
        assertThat(u.emergencies).containsExactly(Emergency.LAND);
        Await.until("the station hears the acknowledgement",
                () -> heard(station, 7).map(s -> s.ackSession() == 99 && s.ackSeq() == 1).orElse(false));
        assertThat(heard(station, 7).orElseThrow().ackText()).isEqualTo("UAV 7: LAND sent");
        assertThat(u.endpoint.staleCommands()).isZero();
    }

    @Test
    void aStaleCommandIsIgnoredAndANewSessionIsAccepted() throws Exception {
        CompanionStation station = station();
        Uav u = uav(7);
        awaitHeard(station, 7);

        sendRaw(command(KEY, 99, 5, -1, ControlCommand.LAND, null), command(KEY, 99, 4, -1, ControlCommand.RTL, null));

        Await.until("UAV 7 saw the stale RTL", () -> u.endpoint.staleCommands() == 1);
        assertThat(u.emergencies).containsExactly(Emergency.LAND);
        Await.until("UAV 7 acknowledges seq 5", () -> heard(station, 7).map(s -> s.ackSeq() == 5).orElse(false));

        // a restarted companion: another session, numbered from 1 again
        sendRaw(command(KEY, 100, 1, 7, ControlCommand.RTL, null));

        Await.until("UAV 7 acts on the new session's RTL", () -> u.emergencies.size() == 2);
        assertThat(u.emergencies).containsExactly(Emergency.LAND, Emergency.RTL);
        Await.until("UAV 7 acknowledges the new session",
                () -> heard(station, 7).map(s -> s.ackSession() == 100 && s.ackSeq() == 1).orElse(false));
        assertThat(u.endpoint.staleCommands()).isEqualTo(1);
    }

    @Test
    void datagramsOfAForeignProgramAreIgnoredAndCounted() throws Exception {
        CompanionStation station = station();
        Uav u = uav(3);
        awaitHeard(station, 3);
        long beacons = station.version();
        Await.until("beacons flow for a while", () -> station.version() >= beacons + 2);
        byte[] junk = new byte[40];
        new Random(7).nextBytes(junk);
        byte[] otherKey = command(ControlKey.fromPassphrase("another swarm"), 5, 1, -1, ControlCommand.LAND, null);
        byte[] valid = command(KEY, 5, 1, -1, ControlCommand.SETUP,
                new Swarm(List.of(new Swarm.Member(3, 1, 2))));
        byte[] truncated = Arrays.copyOf(valid, valid.length - 1);

        sendRaw(junk, otherKey, truncated);

        Await.until("UAV 3 rejected all three", () -> u.endpoint.rejectedDatagrams() == 3);
        Await.until("the station rejected all three", () -> station.rejectedDatagrams() == 3);
        assertThat(u.emergencies).isEmpty();
        assertThat(u.endpoint.awaitSetup(new CountDownLatch(0))).isEmpty();
        // nothing was acted on: the first command that counts is the station's, and it is the first UAV 3 acts on
        CommandTicket setup = station.send(ControlCommand.SETUP, OptionalInt.empty());
        assertThat(setup.awaitComplete(WAIT)).isTrue();
        assertThat(setup.acknowledged()).containsExactly(Map.entry(3, "setup accepted: member 1 of 1"));
        assertThat(u.endpoint.rejectedDatagrams()).isEqualTo(3);
        assertThat(u.endpoint.staleCommands()).isZero();
    }

    @Test
    void startBeforeSetupIsRefused() throws Exception {
        CompanionStation station = station();
        Uav u = uav(3);
        awaitHeard(station, 3);

        CommandTicket start = station.send(ControlCommand.START, OptionalInt.empty());

        assertThat(start.awaitComplete(WAIT)).isTrue();
        assertThat(start.acknowledged()).containsExactly(Map.entry(3, "refused: no setup yet"));
        assertThat(u.endpoint.awaitStart(new CountDownLatch(0))).isFalse();
        // the refused START was not kept for later: after SETUP, only a new START starts
        assertThat(station.send(ControlCommand.SETUP, OptionalInt.empty()).awaitComplete(WAIT)).isTrue();
        CompletableFuture<Boolean> started = awaitStartAsync(u.endpoint, new CountDownLatch(1));
        assertThat(started).isNotDone();
        CommandTicket again = station.send(ControlCommand.START, OptionalInt.empty());
        assertThat(again.awaitComplete(WAIT)).isTrue();
        assertThat(again.acknowledged()).containsExactly(Map.entry(3, "start accepted"));
        assertThat(started.get(10, TimeUnit.SECONDS)).isTrue();
    }

    @Test
    void aSetupNamingASwarmWithoutThisUavIsRefusedAndALaterOneAccepted() throws Exception {
        CompanionStation station = station();
        Uav u = uav(7);
        awaitHeard(station, 7);
        Swarm others = new Swarm(List.of(new Swarm.Member(1, 0, 0), new Swarm.Member(2, 0, 0)));

        sendRaw(command(KEY, 42, 1, -1, ControlCommand.SETUP, others));

        Await.until("UAV 7 refuses", () -> heard(station, 7).map(s -> s.ackSession() == 42).orElse(false));
        assertThat(heard(station, 7).orElseThrow().ackText()).isEqualTo("refused: UAV 7 is not in the swarm");
        assertThat(u.endpoint.awaitSetup(new CountDownLatch(0))).isEmpty();
        CommandTicket setup = station.send(ControlCommand.SETUP, OptionalInt.empty());
        assertThat(setup.awaitComplete(WAIT)).isTrue();
        assertThat(setup.acknowledged()).containsExactly(Map.entry(7, "setup accepted: member 1 of 1"));
        assertThat(u.endpoint.awaitSetup(new CountDownLatch(1))).hasValueSatisfying(
                s -> assertThat(s.members()).extracting(Swarm.Member::id).containsExactly(7));
    }

    @Test
    void theStopLatchEndsTheWaitsEmpty() throws Exception {
        Uav u = uav(3);
        CountDownLatch stop = new CountDownLatch(1);
        CompletableFuture<Optional<Swarm>> setup = awaitSetupAsync(u.endpoint, stop);
        CompletableFuture<Boolean> start = awaitStartAsync(u.endpoint, stop);
        Await.until("both wait", () -> Thread.getAllStackTraces().keySet().stream()
                .filter(t -> t.getName().equals("test-await") && t.getState() == Thread.State.TIMED_WAITING)
                .count() == 2);
        assertThat(setup).isNotDone();

        stop.countDown();

        assertThat(setup.get(10, TimeUnit.SECONDS)).isEmpty();
        assertThat(start.get(10, TimeUnit.SECONDS)).isFalse();
    }

    @Test
    void closingEndsAWaitingAwaitSetup() throws Exception {
        Uav u = uav(3);
        CompletableFuture<Optional<Swarm>> setup = awaitSetupAsync(u.endpoint, new CountDownLatch(1));

        u.endpoint.close();

        assertThat(setup.get(10, TimeUnit.SECONDS)).isEmpty();
    }

    @Test
    void closeStopsTheThreadsAndFreesThePort() throws Exception {
        CompanionStation station = station();
        Uav u = uav(3);
        awaitHeard(station, 3);
        assertThat(liveThreadsNamed("uav-control-receive", "uav-control-status", "companion-receive",
                "companion-resend")).hasSize(4);

        u.endpoint.close();
        station.close();
        u.endpoint.close();
        station.close();

        assertThat(liveThreadsNamed("uav-control-receive", "uav-control-status", "companion-receive",
                "companion-resend")).isEmpty();
        // without SO_REUSEADDR this bind fails while any control socket still holds the port
        try (DatagramSocket again = new DatagramSocket(port)) {
            assertThat(again.getLocalPort()).isEqualTo(port);
        }
        assertThatThrownBy(() -> station.send(ControlCommand.LAND, OptionalInt.of(3)))
                .isInstanceOf(IllegalStateException.class).hasMessageContaining("closed");
    }

    @Test
    void aPortHeldByAnotherProgramIsAnErrorNamingIt() throws Exception {
        try (DatagramSocket holder = new DatagramSocket(port)) {
            assertThat(holder.getReuseAddress()).isFalse();
            assertThatThrownBy(() -> new UavControlEndpoint(3, config(), new Uav(3)::status, e -> ""))
                    .isInstanceOf(UncheckedIOException.class).hasMessageContaining("UAV 3")
                    .hasMessageContaining(":" + port);
            assertThatThrownBy(() -> new CompanionStation(config()))
                    .isInstanceOf(UncheckedIOException.class).hasMessageContaining(":" + port);
        }
        assertThat(liveThreadsNamed("uav-control-receive", "companion-receive")).isEmpty();
    }

    @Test
    void aThrowingStatusSupplierDoesNotStopTheBeacon() throws Exception {
        CompanionStation station = station();
        AtomicInteger calls = new AtomicInteger();
        Uav real = new Uav(5);
        endpoint(5, () -> {
            if (calls.incrementAndGet() <= 2) {
                throw new IllegalStateException("telemetry not ready");
            }
            return real.status();
        }, real::handle);

        Await.until("UAV 5 is heard with an unknown status",
                () -> heard(station, 5).map(s -> s.state().equals("UNKNOWN")).orElse(false));
        assertThat(heard(station, 5).orElseThrow().latDeg()).isNaN();
        Await.until("UAV 5's real status arrives once the supplier works",
                () -> heard(station, 5).map(s -> s.state().equals("WAITING_SETUP")).orElse(false));
        assertThat(calls.get()).isGreaterThanOrEqualTo(3);
    }

    @Test
    void aSupplierThatAlwaysThrowsStillLetsTheAcknowledgementsThrough() throws Exception {
        CompanionStation station = station();
        List<Emergency> got = new CopyOnWriteArrayList<>();
        endpoint(6, () -> {
            throw new IllegalStateException("broken");
        }, e -> {
            got.add(e);
            return "landing";
        });
        awaitHeard(station, 6);

        CommandTicket land = station.send(ControlCommand.LAND, OptionalInt.of(6));

        assertThat(land.awaitComplete(WAIT)).isTrue();
        assertThat(land.acknowledged()).containsExactly(Map.entry(6, "landing"));
        assertThat(got).containsExactly(Emergency.LAND);
    }

    @Test
    void sendingWithNobodyHeardOrToAnUnknownUavIsRefused() {
        CompanionStation station = station();
        assertThatThrownBy(() -> station.send(ControlCommand.SETUP, OptionalInt.empty()))
                .isInstanceOf(IllegalStateException.class).hasMessage("no UAV heard in the last 5 s: SETUP not sent");
        uav(3);
        awaitHeard(station, 3);
        assertThatThrownBy(() -> station.send(ControlCommand.LAND, OptionalInt.of(9)))
                .isInstanceOf(IllegalStateException.class).hasMessage("UAV 9 has not been heard: LAND not sent");
    }

    @Test
    void aCommandNobodyAcknowledgesIsResentUntilTheWindowEnds() throws Exception {
        CompanionStation station = station();
        Uav u = uav(8);
        awaitHeard(station, 8);
        u.endpoint.close();
        List<byte[]> seen = new CopyOnWriteArrayList<>();
        DatagramSocket listener = new DatagramSocket(null);
        listener.setReuseAddress(true);
        listener.bind(new java.net.InetSocketAddress(port));
        Thread t = new Thread(() -> {
            byte[] buf = new byte[2048];
            DatagramPacket p = new DatagramPacket(buf, buf.length);
            while (!listener.isClosed()) {
                try {
                    listener.receive(p);
                    seen.add(Arrays.copyOf(buf, p.getLength()));
                } catch (java.io.IOException e) {
                    return;
                }
            }
        }, "test-listener");
        t.start();
        try {
            long sent = System.nanoTime();
            CommandTicket land = station.send(ControlCommand.LAND, OptionalInt.of(8));

            assertThat(land.awaitComplete(Duration.ofSeconds(20))).isFalse();
            double waitedS = (System.nanoTime() - sent) / 1e9;
            // resent for 5 s, acknowledgements taken 1 s longer
            assertThat(waitedS).isBetween(5.9, 12.0);
            assertThat(land.acknowledged()).isEmpty();
            long copies = seen.stream().filter(d -> ControlWire.decode(d, KEY)
                    .filter(m -> m instanceof CommandMessage c && c.command() == ControlCommand.LAND).isPresent())
                    .count();
            // once at once, then every 200 ms for 5 s: about 25
            assertThat(copies).isBetween(15L, 30L);
        } finally {
            listener.close();
            t.join(10_000);
        }
    }

    private static List<Thread> liveThreadsNamed(String... names) {
        List<String> wanted = List.of(names);
        return Thread.getAllStackTraces().keySet().stream()
                .filter(t -> t.isAlive() && wanted.contains(t.getName())).toList();
    }
}
