package org.ardusim.vehicle;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.ByteBuffer;
import java.nio.channels.WritableByteChannel;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.locks.Lock;
import java.util.function.BooleanSupplier;
import java.util.function.Predicate;
import org.ardusim.copter.CommandResult;
import org.ardusim.copter.Controller;
import org.ardusim.copter.ControllerConfig;
import org.ardusim.link.ClockLoop;
import org.ardusim.link.InProcessLink;
import org.ardusim.link.Link;
import org.ardusim.link.LinkHandler;
import org.ardusim.mavlink.CopterMode;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mavlink.MavDataStream;
import org.ardusim.mavlink.MavModeFlag;
import org.ardusim.mavlink.MavResult;
import org.ardusim.mavlink.MavlinkEncoder;
import org.ardusim.mavlink.MavlinkFrame;
import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MavlinkParser;
import org.ardusim.mavlink.messages.CommandAck;
import org.ardusim.mavlink.messages.CommandLong;
import org.ardusim.mavlink.messages.Heartbeat;
import org.ardusim.mavlink.messages.RequestDataStream;
import org.ardusim.time.ClockCondition;
import org.ardusim.time.ClockKind;
import org.ardusim.time.ExperimentClock;
import org.ardusim.vehicle.net.Connection;
import org.ardusim.vehicle.net.LocalServer;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * An in-process fleet: real vehicles reached through {@link InProcessLink}s on a {@link ClockLoop}, with no socket,
 * no port and no network thread; and a fleet's physics loop on a clock of kind {@link ClockKind#VIRTUAL}.
 */
@Timeout(60)
class InProcessFleetTest {
    private static final Duration T = Duration.ofSeconds(20);

    /** A GCS end on a link: decodes what arrives (on the loop) into a log that the test waits on. */
    private static final class Gcs implements LinkHandler {
        record In(MavlinkMessage msg, int sysId) {
        }

        final CountDownLatch connected = new CountDownLatch(1);
        final CompletableFuture<String> disconnected = new CompletableFuture<>();
        final List<In> log = new ArrayList<>();
        volatile boolean onLoop = true;
        private final MavlinkParser parser = new MavlinkParser(f -> {
            synchronized (log) {
                log.add(new In(f.decode(), f.sysId()));
                log.notifyAll();
            }
        });
        private final ClockLoop loop;

        Gcs(ClockLoop loop) {
            this.loop = loop;
        }

        @Override
        public void onConnected() {
            onLoop &= loop.inLoop();
            connected.countDown();
        }

        @Override
        public void onBytes(ByteBuffer data) {
            onLoop &= loop.inLoop();
            parser.feed(data);
        }

        @Override
        public void onDisconnected(String reason) {
            onLoop &= loop.inLoop();
            disconnected.complete(reason);
        }

        <M extends MavlinkMessage> In await(Class<M> type, Predicate<M> p) throws InterruptedException {
            long deadline = System.nanoTime() + T.toNanos();
            int i = 0;
            synchronized (log) {
                while (true) {
                    for (; i < log.size(); i++) {
                        In m = log.get(i);
                        if (type.isInstance(m.msg()) && p.test(type.cast(m.msg()))) {
                            return m;
                        }
                    }
                    long left = deadline - System.nanoTime();
                    assertThat(left).as("a " + type.getSimpleName() + " within " + T).isPositive();
                    TimeUnit.NANOSECONDS.timedWait(log, left);
                }
            }
        }
    }

    private static Link link(Fleet fleet, int i, ClockLoop loop) {
        return new InProcessLink(loop, "vehicle-" + i, (ex, toGcs, closed) -> fleet.connect(i, ex, toGcs, closed));
    }

    private static boolean alive(String name) {
        return Thread.getAllStackTraces().keySet().stream().anyMatch(t -> t.isAlive() && t.getName().equals(name));
    }

    /** Waits (through the clock, at most {@link #T} of wall time) for a state the vehicles publish every 10 steps. */
    private static void awaitState(ExperimentClock clock, BooleanSupplier state, String what) throws Exception {
        long deadline = System.nanoTime() + T.toNanos();
        while (!state.getAsBoolean()) {
            assertThat(System.nanoTime()).as(what + " within " + T).isLessThan(deadline);
            clock.sleep(Duration.ofMillis(20));
        }
    }

    @Test
    void vehiclesAreReachedInProcessWithNoSocket() throws Exception {
        Set<String> before = FleetHarness.threadNames();
        ExperimentClock clock = ExperimentClock.scaled(5);
        FleetConfig config = FleetConfig.of(2).withBasePort(0).withGpsLockDelayS(0.5).withInProcess(true);
        Fleet fleet = Fleet.start(config, clock);
        ClockLoop loop = new ClockLoop("ardusim-test-inproc-loop", clock);
        try {
            assertThat(fleet.port(0)).isEqualTo(-1);
            assertThat(fleet.ports()).containsExactly(-1, -1);
            assertThat(alive("ardusim-vehicle-net")).as("no network thread").isFalse();

            Gcs g0 = new Gcs(loop);
            Gcs g1 = new Gcs(loop);
            Link l0 = link(fleet, 0, loop);
            Link l1 = link(fleet, 1, loop);
            assertThat(l0.send(new byte[] {1, 2, 3}, 0, 3)).as("not open yet: dropped").isFalse();
            assertThat(l0.droppedBytes()).isEqualTo(3);
            l0.open(g0);
            l1.open(g1);
            assertThat(g0.connected.await(10, TimeUnit.SECONDS)).isTrue();
            assertThat(g1.connected.await(10, TimeUnit.SECONDS)).isTrue();
            assertThat(l0.isConnected()).isTrue();
            assertThat(l0.describe()).isEqualTo("inproc:vehicle-0");
            assertThat(fleet.connections()).isEqualTo(2);

            assertThat(g0.await(Heartbeat.class, h -> true).sysId()).as("vehicle 0 is system 1").isEqualTo(1);
            assertThat(g1.await(Heartbeat.class, h -> true).sysId()).as("vehicle 1 is system 2").isEqualTo(2);
            awaitState(clock, () -> fleet.snapshot(0).links() == 1, "vehicle 0 sees its GCS link");

            MavlinkEncoder encoder = new MavlinkEncoder(255, 190);
            byte[] frame = new byte[MavlinkFrame.MAX_FRAME_LENGTH];
            int n = encoder.encode(new CommandLong(2, 1, MavCmd.DO_SET_MODE, 0, MavModeFlag.CUSTOM_MODE_ENABLED,
                    CopterMode.GUIDED.number(), 0, 0, 0, 0, 0), false, frame, 0);
            CompletableFuture<Boolean> sent = new CompletableFuture<>();
            loop.execute(() -> sent.complete(l1.send(frame, 0, n)));   // as a Controller does, on its loop
            assertThat(sent.get(10, TimeUnit.SECONDS)).isTrue();
            Gcs.In ack = g1.await(CommandAck.class, a -> a.command() == MavCmd.DO_SET_MODE);
            assertThat(ack.sysId()).isEqualTo(2);
            assertThat(((CommandAck) ack.msg()).result()).isEqualTo(MavResult.ACCEPTED);
            g1.await(Heartbeat.class, h -> h.customMode() == CopterMode.GUIDED.number());

            l0.close();   // the vehicle sees its link close; the handler hears nothing more
            awaitState(clock, () -> fleet.snapshot(0).links() == 0, "vehicle 0 sees its GCS link close");
            assertThat(fleet.connections()).isEqualTo(1);
            assertThat(l0.isConnected()).isFalse();
            assertThat(l0.send(frame, 0, n)).isFalse();

            fleet.close();
            assertThat(g1.disconnected.get(10, TimeUnit.SECONDS)).isEqualTo("fleet closed");
            assertThat(l1.isConnected()).isFalse();
            assertThat(g0.disconnected).as("closed by its own side: no handler call").isNotDone();
            assertThat(alive("ardusim-physics")).as("no fleet thread left").isFalse();
            assertThat(g0.onLoop && g1.onLoop).as("every handler call on the loop").isTrue();
            assertThatThrownBy(() -> fleet.connect(0, loop, b -> { }, r -> { }))
                    .isInstanceOf(IllegalStateException.class);
        } finally {
            fleet.close();
            loop.close();
        }
        assertThat(FleetHarness.threadNames()).as("no thread left").isSubsetOf(before);
    }

    @Test
    void theVehiclesBytesWaitInABoundedWindowWhenTheGcsLoopDoesNotRun() throws Exception {
        ExperimentClock clock = ExperimentClock.scaled(5);
        try (Fleet fleet = Fleet.start(FleetConfig.of(1).withGpsLockDelayS(0.5).withInProcess(true), clock)) {
            List<Runnable> held = new ArrayList<>();   // an executor that does not run them: a stalled GCS loop
            long[] delivered = new long[1];
            WritableByteChannel toVehicle = fleet.connect(0, r -> {
                synchronized (held) {
                    held.add(r);
                }
            }, b -> delivered[0] += b.remaining(), r -> { });
            byte[] frame = new byte[MavlinkFrame.MAX_FRAME_LENGTH];
            int n = new MavlinkEncoder(255, 190).encode(new RequestDataStream(1, 1, MavDataStream.ALL, 50, 1), false,
                    frame, 0);
            toVehicle.write(ByteBuffer.wrap(frame, 0, n));   // telemetry at 50 Hz
            long[] dropped = new long[1];
            awaitState(clock, () -> {
                fleet.withVehicles(() -> {
                    List<Connection> links = fleet.vehicle(0).links;
                    dropped[0] = links.isEmpty() ? 0 : links.get(0).droppedFrames();
                });
                return dropped[0] > 0;
            }, "the vehicle drops frames once its buffer and the in-flight window are full");
            double t = fleet.snapshot(0).timeS();
            List<Runnable> tasks;
            synchronized (held) {
                tasks = new ArrayList<>(held);
            }
            tasks.forEach(Runnable::run);
            assertThat(delivered[0]).as("what was handed to the stalled GCS: the window at most")
                    .isPositive().isLessThanOrEqualTo(LocalServer.IN_FLIGHT_LIMIT);
            awaitState(clock, () -> fleet.snapshot(0).timeS() > t, "the physics loop goes on");
        }
    }

    @Test
    void aControllerOnAClockLoopFliesAnInProcessVehicle() throws Exception {
        Set<String> before = FleetHarness.threadNames();
        ExperimentClock clock = ExperimentClock.scaled(10);
        try (Fleet fleet = Fleet.start(FleetConfig.of(1).withGpsLockDelayS(0.5).withInProcess(true), clock);
             ClockLoop loop = new ClockLoop("ardusim-test-controller-loop", clock);
             Controller c = new Controller(link(fleet, 0, loop), ControllerConfig.defaults(0)).start()) {
            assertThat(c.awaitReady(T)).as("ready over the in-process link").isTrue();
            assertThat(c.setMode(CopterMode.GUIDED).ok()).isTrue();
            CommandResult armed = c.arm();
            assertThat(armed.ok()).as("%s", armed).isTrue();
            CommandResult up = c.takeOff(10);
            assertThat(up.ok()).as("%s", up).isTrue();
            assertThat(c.telemetry().altitudeRelM()).isGreaterThanOrEqualTo(9.0);   // as over TCP (FleetIntegrationTest)
        }
        assertThat(FleetHarness.threadNames()).as("no thread left").isSubsetOf(before);
    }

    /** A sped-up clock that says it is virtual: it cannot be held nor paced, as a clock that jumps. */
    private static final class VirtualKindClock implements ExperimentClock {
        private final ExperimentClock time = ExperimentClock.scaled(5);

        @Override
        public ClockKind kind() {
            return ClockKind.VIRTUAL;
        }

        @Override
        public long nanoTime() {
            return time.nanoTime();
        }

        @Override
        public void sleepUntil(long nanos) throws InterruptedException {
            time.sleepUntil(nanos);
        }

        @Override
        public double rate() {
            return 0;
        }

        @Override
        public double askedRate() {
            return 0;
        }

        @Override
        public void setRate(double rate) {
            throw new UnsupportedOperationException("virtual");
        }

        @Override
        public double lowestRate() {
            return 0;
        }

        @Override
        public long wallNanosFor(long experimentNanos) {
            return experimentNanos <= 0 ? 0 : Long.MAX_VALUE;
        }

        @Override
        public ClockCondition newCondition(Lock lock) {
            return time.newCondition(lock);
        }
    }

    @Test
    void aVirtualClockRunsThePhysicsLoopUnheldAndUnpaced() throws Exception {
        VirtualKindClock clock = new VirtualKindClock();
        try (Fleet fleet = Fleet.start(FleetConfig.of(1).withGpsLockDelayS(0.5).withInProcess(true), clock)) {
            awaitState(clock, () -> fleet.snapshot(0).timeS() >= 0.5, "0.5 s of vehicle time");
            assertThat(alive("ardusim-physics")).isTrue();
        }
        assertThat(alive("ardusim-physics")).isFalse();
    }
}
