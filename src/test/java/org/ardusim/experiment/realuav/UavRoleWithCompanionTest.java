package org.ardusim.experiment.realuav;

import static org.assertj.core.api.Assertions.assertThat;

import com.google.gson.JsonParser;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.OptionalInt;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;
import org.ardusim.cli.Main;
import org.ardusim.experiment.remote.CommandTicket;
import org.ardusim.experiment.remote.CompanionStation;
import org.ardusim.experiment.remote.ControlCommand;
import org.ardusim.experiment.remote.ControlConfig;
import org.ardusim.experiment.remote.ControlKey;
import org.ardusim.experiment.remote.HeardUav;
import org.ardusim.mavlink.CopterMode;
import org.ardusim.vehicle.Fleet;
import org.ardusim.vehicle.FleetConfig;
import org.ardusim.vehicle.Home;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * The uav role driven by a companion, in one JVM over loopback: the role (serial side on a PTY to an embedded
 * vehicle) waits for the companion's setup and start, reports its states, flies its mission, and obeys an
 * emergency LAND in flight: its protocol is stopped, the vehicle lands where it is instead of flying on, and the
 * run ends INTERRUPTED with its results.
 */
@Timeout(value = 120, unit = TimeUnit.SECONDS)
class UavRoleWithCompanionTest {
    private static final InetAddress LOOPBACK_BROADCAST = loopbackBroadcast();

    @TempDir
    Path dir;

    /** A mission with a far last waypoint: still flying when the emergency comes. */
    static final String MISSION = String.join("\n",
            "QGC WPL 110",
            "0\t1\t0\t16\t0\t0\t0\t0\t39.48200000\t-0.34600000\t0\t1",
            "1\t0\t3\t22\t0\t0\t0\t0\t0\t0\t10\t1",
            "2\t0\t3\t16\t0\t0\t0\t0\t39.48600000\t-0.34600000\t10\t1",
            "3\t0\t3\t21\t0\t0\t0\t0\t39.48600000\t-0.34600000\t0\t1", "");

    @Test
    void theRoleWaitsForSetupAndStartThenLandsOnTheCompanionsEmergency() throws Exception {
        PtyBridge.requireSocat();
        Path mission = Files.writeString(dir.resolve("mission.waypoints"), MISSION);
        int radioPort = freePort();
        int controlPort = freePort();
        Path config = Files.writeString(dir.resolve("uav.json"), "{\"uav\": {\"id\": 5, \"serialPort\": \""
                + dir.resolve("ttyV0") + "\", \"broadcast\": \"127.255.255.255\", \"radioPort\": " + radioPort
                + ", \"controlPort\": " + controlPort + ", \"controlKey\": \"test key\"}, \"protocol\": {\"name\": "
                + "\"mission\"}, \"missions\": {\"path\": \"" + mission + "\"}, \"output\": {\"folder\": \""
                + dir.resolve("results") + "\"}}");
        FleetConfig fc = FleetConfig.of(1).withBasePort(0).withGpsLockDelayS(0)
                .withHomes(List.of(new Home(39.482, -0.346, 0, 0)));
        ControlConfig cc = new ControlConfig(LOOPBACK_BROADCAST, controlPort, null,
                ControlKey.fromPassphrase("test key"));
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        PrintStream oldOut = System.out;
        PrintStream oldErr = System.err;
        try (Fleet fleet = Fleet.start(fc);
             PtyBridge pty = PtyBridge.toTcp(dir, "ttyV0", fleet.port(0));
             CompanionStation station = new CompanionStation(cc)) {
            System.setOut(new PrintStream(out, true, StandardCharsets.UTF_8));
            System.setErr(new PrintStream(err, true, StandardCharsets.UTF_8));
            CompletableFuture<Integer> role = CompletableFuture.supplyAsync(
                    () -> Main.execute("uav", "--config", config.toString()));

            awaitState(station, "WAITING_SETUP", Duration.ofSeconds(60));
            assertThat(fleet.snapshot(0).armed()).as("nothing flies before start").isFalse();
            CommandTicket setup = station.send(ControlCommand.SETUP, OptionalInt.empty());
            assertThat(setup.awaitComplete(Duration.ofSeconds(5))).isTrue();
            assertThat(setup.acknowledged().get(5)).contains("accepted");
            awaitState(station, "READY_TO_START", Duration.ofSeconds(30));
            assertThat(fleet.snapshot(0).armed()).as("the mission protocol has no setup flight").isFalse();

            assertThat(station.send(ControlCommand.START, OptionalInt.of(5)).awaitComplete(Duration.ofSeconds(5)))
                    .isTrue();
            awaitState(station, "TEST_IN_PROGRESS", Duration.ofSeconds(10));
            await(() -> fleet.snapshot(0).altRelM() > 8, Duration.ofSeconds(60), "airborne in AUTO");
            double northAtEmergency = fleet.snapshot(0).latDeg();

            CommandTicket land = station.send(ControlCommand.LAND, OptionalInt.of(5));
            assertThat(land.awaitComplete(Duration.ofSeconds(5))).isTrue();
            assertThat(land.acknowledged().get(5)).contains("LAND");
            await(() -> fleet.snapshot(0).mode() == CopterMode.LAND, Duration.ofSeconds(10), "LAND mode");
            Integer code = role.get(90, TimeUnit.SECONDS);
            System.setOut(oldOut);
            System.setErr(oldErr);
            assertThat(code).as("interrupted by the emergency; stderr: %s", err).isEqualTo(130);
            assertThat(fleet.snapshot(0).armed()).as("landed and disarmed").isFalse();
            double metresFlownOn = (fleet.snapshot(0).latDeg() - northAtEmergency) * 111_320;
            assertThat(metresFlownOn).as("landed near where the LAND came, not at the far waypoint (440 m on)")
                    .isLessThan(60);
        } finally {
            System.setOut(oldOut);
            System.setErr(oldErr);
        }
        Path folder = Path.of(out.toString(StandardCharsets.UTF_8).strip());
        var summary = JsonParser.parseString(Files.readString(folder.resolve("summary.json"))).getAsJsonObject();
        assertThat(summary.get("outcome").getAsString()).isEqualTo("INTERRUPTED");
        assertThat(summary.toString()).contains("emergency LAND");
        assertThat(Files.readString(folder.resolve("run.log"))).contains("EMERGENCY LAND");
        assertThat(Thread.getAllStackTraces().keySet()).noneMatch(t -> t.getName().startsWith("uav-control-")
                || t.getName().startsWith("serial-"));
    }

    private static void awaitState(CompanionStation station, String state, Duration timeout)
            throws InterruptedException {
        await(() -> station.uavs().stream().map(HeardUav::status).anyMatch(s -> s.uavId() == 5
                && s.state().equals(state)), timeout, "UAV 5 in state " + state + "; heard: " + station.uavs());
    }

    /** Re-checks {@code condition} every 20 ms until true or the timeout (then fails naming it). */
    private static void await(BooleanSupplier condition, Duration timeout, String what) throws InterruptedException {
        long deadline = System.nanoTime() + timeout.toNanos();
        while (!condition.getAsBoolean()) {
            if (System.nanoTime() > deadline) {
                throw new AssertionError("timed out waiting for " + what);
            }
            TimeUnit.MILLISECONDS.sleep(20);
        }
    }

    private static int freePort() throws Exception {
        try (DatagramSocket s = new DatagramSocket(0, InetAddress.getLoopbackAddress())) {
            return s.getLocalPort();
        }
    }

    private static InetAddress loopbackBroadcast() {
        try {
            return InetAddress.getByName("127.255.255.255");
        } catch (java.net.UnknownHostException e) {
            throw new IllegalStateException(e);
        }
    }
}
