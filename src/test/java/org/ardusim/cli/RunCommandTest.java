package org.ardusim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.ardusim.experiment.ReadinessProgress;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/** {@code ardusim run}: bad input gets one line and a non-zero exit, never a stack trace; a good run exits 0. */
class RunCommandTest {
    @TempDir
    Path dir;

    private record Outcome(int code, String out, String err) {
        String lastErrLine() {
            List<String> l = err.lines().toList();
            return l.isEmpty() ? "" : l.get(l.size() - 1);
        }
    }

    private static synchronized Outcome run(String... args) {
        PrintStream oldOut = System.out;
        PrintStream oldErr = System.err;
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        try {
            System.setOut(new PrintStream(out, true, StandardCharsets.UTF_8));
            System.setErr(new PrintStream(err, true, StandardCharsets.UTF_8));
            int code = Main.execute(args);
            return new Outcome(code, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
        } finally {
            System.setOut(oldOut);
            System.setErr(oldErr);
        }
    }

    private static void noStackTrace(Outcome o) {
        assertThat(o.err()).doesNotContain("\tat ").doesNotContain("Exception");
    }

    @Test
    void badConfigValueIsAUsageErrorInOneLine() {
        Outcome o = run("run", "--uavs", "0", "--output", dir.toString());
        assertThat(o.code()).isEqualTo(Main.EXIT_USAGE);
        assertThat(o.err().lines()).containsExactly("ardusim run: uavs.count must be 1..1000, got 0");
        noStackTrace(o);
    }

    @Test
    void missingMissionsAndUnknownKeysAreNamed() {
        Outcome o = run("run", "--missions", dir.resolve("nowhere").toString(), "--set", "radio.rnageM=3");
        assertThat(o.code()).isEqualTo(Main.EXIT_USAGE);
        assertThat(o.err().lines()).hasSize(1);
        assertThat(o.err()).contains("radio.rnageM").contains("radio.rangeM");
        Outcome missing = run("run", "--missions", dir.resolve("nowhere").toString());
        assertThat(missing.code()).isEqualTo(Main.EXIT_USAGE);
        assertThat(missing.err()).contains("missions.path: no such file or folder");
        Outcome noConfig = run("run", "--config", dir.resolve("none.json").toString());
        assertThat(noConfig.code()).isEqualTo(Main.EXIT_USAGE);
        assertThat(noConfig.err()).contains("none.json: no such configuration file");
    }

    @Test
    void malformedMissionIsRefusedWithItsLineNumber() throws Exception {
        Path bad = dir.resolve("bad.waypoints");
        Files.writeString(bad, "QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t39.482\t-0.346\t0\t1\n1\t0\t3\t22\t0\t0\n");
        Outcome o = run("run", "--missions", bad.toString(), "--output", dir.resolve("out").toString());
        assertThat(o.code()).isEqualTo(RunCommand.EXIT_FAILED);
        assertThat(o.lastErrLine()).startsWith("ardusim run: ").contains("bad.waypoints:3");
        assertThat(o.err().lines()).hasSize(1);
        assertThat(dir.resolve("out")).doesNotExist();
        noStackTrace(o);
    }

    @Test
    void unknownProtocolIsNamedWithTheKnownOnes() {
        Outcome o = run("run", "--protocol", "warp", "--output", dir.toString());
        assertThat(o.code()).isEqualTo(RunCommand.EXIT_FAILED);
        assertThat(o.lastErrLine()).contains("unknown protocol 'warp'").contains("mission");
        noStackTrace(o);
    }

    @Test
    @Timeout(60)
    void portInUseIsOneLineNamingThePort() throws Exception {
        try (ServerSocket taken = new ServerSocket(0, 1, InetAddress.getByName("127.0.0.1"))) {
            int port = taken.getLocalPort();
            Outcome o = run("run", "--missions", "missions/single-square.waypoints", "--base-port",
                    String.valueOf(port), "--output", dir.toString());
            assertThat(o.code()).isEqualTo(RunCommand.EXIT_FAILED);
            assertThat(o.lastErrLine()).startsWith("ardusim run: ").contains(String.valueOf(port));
            noStackTrace(o);
        }
        try (var files = Files.list(dir)) {
            assertThat(files).as("nothing started, no results folder").isEmpty();
        }
    }

    @Test
    void missingSitlBinaryIsOneLineSayingWhereToGetIt() {
        Outcome o = run("run", "--backend", "sitl", "--sitl", dir.resolve("arducopter").toString(), "--missions",
                "missions/single-square.waypoints", "--output", dir.toString());
        assertThat(o.code()).as("bad input, found before anything starts").isEqualTo(Main.EXIT_USAGE);
        assertThat(o.err().lines()).hasSize(1);
        assertThat(o.lastErrLine()).startsWith("ardusim run: uavs.sitlBinary: ArduCopter SITL binary not found")
                .contains(dir.resolve("arducopter") + " (does not exist)").contains("--sitl PATH")
                .contains("ARDUSIM_SITL").contains("firmware.ardupilot.org");
        noStackTrace(o);
    }

    @Test
    void theStatusLineShowsTheWaitForReadinessOnOneUpdatingLine() {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        PrintStream ps = new PrintStream(bytes, true, StandardCharsets.UTF_8);
        RunCommand.StatusLine tty = new RunCommand.StatusLine(ps, true, 5);
        tty.readiness(new ReadinessProgress(3, 10, 12.2, List.of("UAV 4: GPS fix 1")));
        tty.readiness(new ReadinessProgress(7, 10, 31.4, List.of()));
        tty.readiness(new ReadinessProgress(10, 10, 33, List.of()));
        String text = bytes.toString(StandardCharsets.UTF_8);
        assertThat(text).isEqualTo("\rwaiting for UAVs ready to arm: 3/10, 12 s"
                + "\rwaiting for UAVs ready to arm: 7/10, 31 s"
                + "\rwaiting for UAVs ready to arm: 10/10, 33 s\n");
    }

    @Test
    @Timeout(120)
    void aGoodRunExitsZeroAndPrintsItsResultsFolder() throws Exception {
        Outcome o = run("run", "--missions", "missions/single-square.waypoints", "--speedup", "10", "--base-port",
                "0", "--output", dir.toString(), "--seed", "7");
        assertThat(o.code()).as(o.err()).isZero();
        Path folder = Path.of(o.out().trim());
        assertThat(folder.getParent()).isEqualTo(dir.toAbsolutePath());
        assertThat(folder.resolve("summary.json")).exists();
        assertThat(Files.readString(folder.resolve("config.json"))).contains("\"seed\": 7");
        assertThat(o.err()).contains("TEST_IN_PROGRESS").contains("COMPLETED");
        noStackTrace(o);
    }
}
