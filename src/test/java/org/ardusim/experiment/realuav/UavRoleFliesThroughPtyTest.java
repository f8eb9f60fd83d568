package org.ardusim.experiment.realuav;

import static org.assertj.core.api.Assertions.assertThat;

import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import java.util.stream.Collectors;
import org.ardusim.cli.Main;
import org.ardusim.time.ExperimentClock;
import org.ardusim.vehicle.Fleet;
import org.ardusim.vehicle.FleetConfig;
import org.ardusim.vehicle.Home;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * The uav role end to end without hardware: its serial side is a socat PTY bridged to one embedded vehicle's
 * TCP port, its radio on UDP loopback, {@code --start-now}. The mission is flown and the results folder parses.
 */
@Timeout(value = 90, unit = TimeUnit.SECONDS)
class UavRoleFliesThroughPtyTest {
    @TempDir
    Path dir;

    static final String MISSION = String.join("\n",
            "QGC WPL 110",
            "0\t1\t0\t16\t0\t0\t0\t0\t39.48200000\t-0.34600000\t0\t1",
            "1\t0\t3\t22\t0\t0\t0\t0\t0\t0\t10\t1",
            "2\t0\t3\t16\t0\t0\t0\t0\t39.48240000\t-0.34600000\t10\t1",
            "3\t0\t3\t21\t0\t0\t0\t0\t39.48240000\t-0.34600000\t0\t1", "");

    @Test
    void theUavRoleFliesAMissionThroughAPtyAndWritesItsResults() throws Exception {
        PtyBridge.requireSocat();
        Set<Thread> before = Thread.getAllStackTraces().keySet();
        Path mission = Files.writeString(dir.resolve("mission.waypoints"), MISSION);
        Path out = dir.resolve("results");
        int radioPort;
        try (DatagramSocket probe = new DatagramSocket(0, InetAddress.getLoopbackAddress())) {
            radioPort = probe.getLocalPort();
        }
        Path config = Files.writeString(dir.resolve("uav.json"), "{\"uav\": {\"id\": 4, \"serialPort\": \""
                + dir.resolve("ttyV0") + "\", \"baud\": 57600, \"broadcast\": \"127.0.0.1\", \"radioPort\": "
                + radioPort + "}, \"protocol\": {\"name\": \"mission\"}, \"missions\": {\"path\": \"" + mission
                + "\"}, \"output\": {\"folder\": \"" + out + "\"}}");
        int code;
        String stdout;
        String stderr;
        FleetConfig fc = FleetConfig.of(1).withBasePort(0).withGpsLockDelayS(0)
                .withHomes(List.of(new Home(39.482, -0.346, 0, 0)));
        try (Fleet fleet = Fleet.start(fc, ExperimentClock.scaled(5));
             PtyBridge pty = PtyBridge.toTcp(dir, "ttyV0", fleet.port(0))) {
            PrintStream oldOut = System.out;
            PrintStream oldErr = System.err;
            ByteArrayOutputStream o = new ByteArrayOutputStream();
            ByteArrayOutputStream e = new ByteArrayOutputStream();
            try {
                System.setOut(new PrintStream(o, true, StandardCharsets.UTF_8));
                System.setErr(new PrintStream(e, true, StandardCharsets.UTF_8));
                code = Main.execute("uav", "--config", config.toString(), "--start-now", "--time-limit", "60");
            } finally {
                System.setOut(oldOut);
                System.setErr(oldErr);
            }
            stdout = o.toString(StandardCharsets.UTF_8).strip();
            stderr = e.toString(StandardCharsets.UTF_8);
            if (code != 0 && !stdout.isEmpty() && Files.exists(Path.of(stdout, "run.log"))) {
                stderr += Files.readString(Path.of(stdout, "run.log"));
            }
            assertThat(code).as("exit code; stderr: %s", stderr).isZero();
            assertThat(fleet.snapshot(0).armed()).as("landed and disarmed").isFalse();
        }
        Path folder = Path.of(stdout);
        String runLog = Files.exists(folder.resolve("run.log")) ? Files.readString(folder.resolve("run.log")) : "";
        assertThat(stderr).as("run.log:%n%s", runLog).contains("COMPLETED");
        assertThat(folder).isDirectory().startsWith(out);
        JsonObject summary = JsonParser.parseString(Files.readString(folder.resolve("summary.json")))
                .getAsJsonObject();
        assertThat(summary.get("outcome").getAsString()).isEqualTo("COMPLETED");
        assertThat(summary.get("protocol").getAsString()).isEqualTo("mission");
        try (var files = Files.list(folder)) {
            List<String> names = files.map(p -> p.getFileName().toString()).sorted().toList();
            assertThat(names).contains("config.json", "summary.json", "report.txt", "run.log", "paths.kml");
            assertThat(names).contains("path_4.csv");
        }
        // nothing of the run is left running: serial threads, link loop, radio, protocol threads (each was joined
        // on close; a thread that has just returned may still be in its exit for a moment)
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(5);
        Set<String> leaked = leaked(before);
        while (!leaked.isEmpty() && System.nanoTime() < deadline) {
            TimeUnit.MILLISECONDS.sleep(20);
            leaked = leaked(before);
        }
        assertThat(leaked).as("threads left by the uav role").isEmpty();
    }

    private static Set<String> leaked(Set<Thread> before) {
        return Thread.getAllStackTraces().keySet().stream()
                .filter(t -> !before.contains(t) && t.isAlive())
                .map(Thread::getName)
                .filter(n -> n.startsWith("serial-") || n.startsWith("ardusim-") || n.startsWith("uav")
                        || n.toLowerCase().contains("radio") || n.toLowerCase().contains("udp"))
                .collect(Collectors.toSet());
    }
}
