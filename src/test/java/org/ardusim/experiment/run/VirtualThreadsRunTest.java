package org.ardusim.experiment.run;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * On Java 24 and later the experiment threads of virtual time are virtual threads ({@code time/VirtualThreads}):
 * an experiment run with them and with platform threads ({@code -Dardusim.virtualThreads=false}) on the same runtime
 * gives the same results folder byte for byte, apart from the wall-clock stamps, with every built-in kind of traffic
 * (the load test's radio, the missions' MAVLink). The build runs on Java 17, so the runs are child JVMs of a Java 24+
 * found on the machine ({@code ARDUSIM_JAVA_VT}, {@code JAVA_HOME}, {@code /usr/lib/jvm/*}); without one the test is
 * skipped, saying so.
 */
class VirtualThreadsRunTest {
    private static final Pattern VERSION = Pattern.compile("version \"(\\d+)");

    @TempDir
    Path dir;

    @Test
    @Timeout(600)
    void virtualAndPlatformThreadsTakeTheSameSteps() throws Exception {
        Path java = javaWithVirtualThreads().orElse(null);
        Assumptions.assumeTrue(java != null, "no Java 24+ found (ARDUSIM_JAVA_VT, JAVA_HOME, /usr/lib/jvm/*): "
                + "the virtual threads of virtual time are not tried");
        List<List<String>> experiments = List.of(
                List.of("--protocol", "loadtest", "--uavs", "20", "--set", "protocol.options.lengthM=100", "--set",
                        "collision.enabled=false", "--seed", "3"),
                List.of("--missions", "missions/ten", "--seed", "5", "--set", "radio.model=FIXED_RANGE"));
        for (int e = 0; e < experiments.size(); e++) {
            Path virtual = run(java, true, experiments.get(e), "virtual-" + e);
            Path platform = run(java, false, experiments.get(e), "platform-" + e);
            Map<String, String> a = VirtualTimeRunTest.contents(virtual);
            Map<String, String> b = VirtualTimeRunTest.contents(platform);
            assertThat(a.keySet()).as("the same files").isEqualTo(b.keySet()).contains("summary.json", "run.log");
            List<String> differ = new ArrayList<>();
            for (String name : a.keySet()) {
                if (!a.get(name).equals(b.get(name).replace("platform-" + e, "virtual-" + e))) {
                    differ.add(name);
                }
            }
            assertThat(differ).as("files that differ between virtual and platform threads, %s", experiments.get(e))
                    .isEmpty();
        }
    }

    /** One run in a child JVM on {@code java}; returns its results folder. */
    private Path run(Path java, boolean virtualThreads, List<String> experiment, String out) throws Exception {
        List<String> cmd = new ArrayList<>(List.of(java.toString(), "-Dardusim.virtualThreads=" + virtualThreads,
                "-cp", System.getProperty("java.class.path"), "org.ardusim.cli.Main", "run", "--virtual-time",
                "--output", dir.resolve(out).toString()));
        cmd.addAll(experiment);
        Path stdout = dir.resolve(out + ".out");
        Path stderr = dir.resolve(out + ".err");
        Process p = new ProcessBuilder(cmd).redirectOutput(stdout.toFile()).redirectError(stderr.toFile()).start();
        try {
            assertThat(p.waitFor(240, TimeUnit.SECONDS)).as("%s ended", cmd).isTrue();
        } finally {
            p.destroyForcibly().waitFor(10, TimeUnit.SECONDS);
        }
        String err = Files.readString(stderr);
        assertThat(p.exitValue()).as(err).isZero();
        assertThat(err).as("the console says which threads").contains(virtualThreads
                ? "virtual time: virtual threads (Java " : "virtual time: platform threads (Java ");
        return Path.of(Files.readString(stdout).strip());
    }

    /** A java of version 24 or later: ARDUSIM_JAVA_VT, then JAVA_HOME, then /usr/lib/jvm/*. */
    static Optional<Path> javaWithVirtualThreads() throws IOException {
        Set<Path> candidates = new LinkedHashSet<>();
        for (String env : List.of("ARDUSIM_JAVA_VT", "JAVA_HOME")) {
            String v = System.getenv(env);
            if (v != null && !v.isBlank()) {
                Path p = Path.of(v);
                candidates.add(Files.isDirectory(p) ? p.resolve("bin/java") : p);
            }
        }
        Path jvms = Path.of("/usr/lib/jvm");
        if (Files.isDirectory(jvms)) {
            try (Stream<Path> s = Files.list(jvms)) {
                s.sorted().forEach(d -> candidates.add(d.resolve("bin/java")));
            }
        }
        for (Path c : candidates) {
            if (Files.isExecutable(c) && feature(c) >= 24) {
                return Optional.of(c);
            }
        }
        return Optional.empty();
    }

    private static int feature(Path java) {
        try {
            Process p = new ProcessBuilder(java.toString(), "-version").redirectErrorStream(true).start();
            String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
            if (!p.waitFor(30, TimeUnit.SECONDS)) {
                p.destroyForcibly();
                return -1;
            }
            Matcher m = VERSION.matcher(out);
            return m.find() ? Integer.parseInt(m.group(1)) : -1;
        } catch (IOException | InterruptedException | NumberFormatException e) {
            return -1;
        }
    }
}
