package org.ardusim.experiment.realuav;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.DatagramSocket;
import java.net.InetAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;
import org.ardusim.experiment.Emergency;
import org.ardusim.experiment.RealUavConfig;
import org.ardusim.experiment.RealUavRunner;
import org.ardusim.experiment.RealUavRunner.RealUavState;
import org.ardusim.experiment.RealUavStartSignal;
import org.ardusim.experiment.RunResult;
import org.ardusim.experiment.Swarm;
import org.ardusim.experiment.output.Outcome;
import org.ardusim.mavlink.CopterMode;
import org.ardusim.vehicle.Fleet;
import org.ardusim.vehicle.FleetConfig;
import org.ardusim.vehicle.Home;
import org.ardusim.vehicle.VehicleSnapshot;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * The real UAV runner's emergencies against an embedded vehicle behind a PTY, the steps given by the test (the
 * companion's channel has its own tests): recover control in flight hands the multicopter to the pilot (LOITER,
 * it stops flying its mission) and the protocol stays stopped; an emergency before setup ends the run at once.
 */
@Timeout(value = 120, unit = TimeUnit.SECONDS)
class RealUavEmergencyTest {
    @TempDir
    Path dir;

    /** Steps released by the test. */
    static final class Steps implements RealUavStartSignal {
        final CountDownLatch setup = new CountDownLatch(1);
        final CountDownLatch start = new CountDownLatch(1);

        @Override
        public Optional<Swarm> awaitSetup(CountDownLatch stop) throws InterruptedException {
            while (!setup.await(20, TimeUnit.MILLISECONDS)) {
                if (stop.getCount() == 0) {
                    return Optional.empty();
                }
            }
            return Optional.of(Swarm.alone(6));
        }

        @Override
        public boolean awaitStart(CountDownLatch stop) throws InterruptedException {
            while (!start.await(20, TimeUnit.MILLISECONDS)) {
                if (stop.getCount() == 0) {
                    return false;
                }
            }
            return true;
        }
    }

    private RealUavConfig config(Path tty) throws Exception {
        Path mission = Files.writeString(dir.resolve("mission.waypoints"), UavRoleWithCompanionTest.MISSION);
        int radioPort;
        try (DatagramSocket probe = new DatagramSocket(0, InetAddress.getLoopbackAddress())) {
            radioPort = probe.getLocalPort();
        }
        Path file = Files.writeString(dir.resolve("uav.json"), "{\"uav\": {\"id\": 6, \"serialPort\": \"" + tty
                + "\", \"broadcast\": \"127.0.0.1\", \"radioPort\": " + radioPort + "}, \"protocol\": {\"name\": "
                + "\"mission\"}, \"missions\": {\"path\": \"" + mission + "\"}, \"output\": {\"folder\": \""
                + dir.resolve("results") + "\"}}");
        return RealUavConfig.load(file);
    }

    private static final FleetConfig FLEET = FleetConfig.of(1).withBasePort(0).withGpsLockDelayS(0)
            .withHomes(List.of(new Home(39.482, -0.346, 0, 0)));

    /** Runs {@code runner} on another thread; returns once it waits for the setup command. */
    private static CompletableFuture<RunResult> runUntilWaitingForSetup(RealUavRunner runner, Steps steps)
            throws InterruptedException {
        CompletableFuture<RunResult> result = CompletableFuture.supplyAsync(() -> {
            try {
                return runner.run(steps);
            } catch (Exception e) {
                throw new IllegalStateException(e);
            }
        });
        await(() -> runner.state() == RealUavState.WAITING_SETUP || result.isDone(), "waiting for setup");
        assertThat(result).as("still running").isNotDone();
        return result;
    }

    @Test
    void recoverControlInFlightHandsTheMulticopterToThePilot() throws Exception {
        PtyBridge.requireSocat();
        try (Fleet fleet = Fleet.start(FLEET);
             PtyBridge pty = PtyBridge.toTcp(dir, "ttyV0", fleet.port(0))) {
            RealUavRunner runner = new RealUavRunner(config(pty.path()));
            Steps steps = new Steps();
            CompletableFuture<RunResult> result = runUntilWaitingForSetup(runner, steps);
            steps.setup.countDown();
            await(() -> runner.state() == RealUavState.READY_TO_START, "ready to start");
            steps.start.countDown();
            await(() -> fleet.snapshot(0).altRelM() > 8 && fleet.snapshot(0).mode() == CopterMode.AUTO,
                    "flying the mission in AUTO");

            String ack = runner.emergency(Emergency.RECOVER_CONTROL);
            assertThat(ack).contains("RC overrides released").contains("LOITER");
            assertThat(runner.state()).isEqualTo(RealUavState.EMERGENCY);
            await(() -> fleet.snapshot(0).mode() == CopterMode.LOITER, "LOITER: the pilot's sticks fly it");
            VehicleSnapshot a = fleet.snapshot(0);
            await(() -> Math.hypot(fleet.snapshot(0).vxMps(), fleet.snapshot(0).vyMps()) < 0.5, "holding position");
            VehicleSnapshot b = fleet.snapshot(0);
            assertThat(b.armed()).as("still flying: it is the pilot's now").isTrue();
            assertThat(b.mode()).as("the stopped protocol did not take it back").isEqualTo(CopterMode.LOITER);
            assertThat((b.latDeg() - a.latDeg()) * 111_320).as("it stopped instead of flying on north")
                    .isLessThan(30);

            runner.stop("interrupted by a signal (Ctrl-C)");
            RunResult r = result.get(30, TimeUnit.SECONDS);
            assertThat(r.outcome()).isEqualTo(Outcome.INTERRUPTED);
            assertThat(r.reason()).contains("emergency RECOVER_CONTROL").contains("Ctrl-C");
            assertThat(r.folder()).isPresent();
        }
    }

    @Test
    void anEmergencyBeforeSetupEndsTheRunWithoutFlying() throws Exception {
        PtyBridge.requireSocat();
        try (Fleet fleet = Fleet.start(FLEET);
             PtyBridge pty = PtyBridge.toTcp(dir, "ttyV0", fleet.port(0))) {
            RealUavRunner runner = new RealUavRunner(config(pty.path()));
            Steps steps = new Steps();
            CompletableFuture<RunResult> result = runUntilWaitingForSetup(runner, steps);
            assertThat(runner.emergency(Emergency.LAND)).contains("LAND sent");
            RunResult r = result.get(30, TimeUnit.SECONDS);
            assertThat(r.outcome()).isEqualTo(Outcome.INTERRUPTED);
            assertThat(r.reason()).contains("emergency LAND");
            assertThat(r.folder()).as("results written").isPresent();
            assertThat(fleet.snapshot(0).armed()).isFalse();
            assertThat(runner.emergency(Emergency.RTL)).as("after the end").startsWith("refused");
        }
    }

    /** Re-checks {@code condition} every 20 ms for up to 60 s. */
    private static void await(BooleanSupplier condition, String what) throws InterruptedException {
        long deadline = System.nanoTime() + Duration.ofSeconds(60).toNanos();
        while (!condition.getAsBoolean()) {
            if (System.nanoTime() > deadline) {
                throw new AssertionError("timed out waiting for " + what);
            }
            TimeUnit.MILLISECONDS.sleep(20);
        }
    }
}
