package org.ardusim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.google.gson.JsonParser;
import java.nio.file.FileSystems;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardWatchEventKinds;
import java.nio.file.WatchEvent;
import java.nio.file.WatchKey;
import java.nio.file.WatchService;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ThreadLocalRandom;
import java.util.concurrent.TimeUnit;
import org.ardusim.experiment.output.BatchIndex;
import org.ardusim.experiment.output.ResultsFolder;
import org.ardusim.testing.Sigint;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.condition.EnabledOnOs;
import org.junit.jupiter.api.condition.OS;
import org.junit.jupiter.api.io.TempDir;

/**
 * Ctrl-C: SIGINT to a real {@code ardusim batch --jobs 2} process (a JVM on the test class path) while two runs
 * fly stops both — their results written and marked INTERRUPTED, in the index — starts no other, and the process
 * ends with 130 leaving no process behind.
 */
@EnabledOnOs({OS.LINUX, OS.MAC})
class BatchInterruptTest {
    @TempDir
    Path dir;

    @Test
    @Timeout(120)
    void sigintWithTwoRunsFlyingStopsBothAndStartsNoOther() throws Exception {
        int base = 31000 + 10 * ThreadLocalRandom.current().nextInt(0, 190);
        Path batch = Files.writeString(dir.resolve("sweep.json"), """
                {"base": {"missions": {"path": "missions/ten"}, "uavs": {"count": 1, "basePort": %d},
                          "simulation": {"speedup": 2, "timeLimitS": 600}},
                 "vary": {"radio.model": ["UNRESTRICTED", "FIXED_RANGE"]}, "repetitions": 2}
                """.formatted(base));
        Path out = Files.createDirectories(dir.resolve("out"));
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        ProcessBuilder pb = new ProcessBuilder(Sigint.receivable(List.of(java, "-cp",
                System.getProperty("java.class.path"), "org.ardusim.cli.Main", "batch", batch.toString(), "--jobs",
                "2", "--output", out.toString())));
        pb.redirectOutput(dir.resolve("stdout.txt").toFile());
        pb.redirectError(dir.resolve("stderr.txt").toFile());
        Process child;
        try (WatchService watch = FileSystems.getDefault().newWatchService()) {
            out.register(watch, StandardWatchEventKinds.ENTRY_CREATE);
            child = pb.start();
            try {
                // a run's results folder appears (as <name>.incomplete) once its UAVs are up, as its test starts
                Set<String> testing = new HashSet<>();
                while (testing.size() < 2) {
                    WatchKey key = watch.poll(90, TimeUnit.SECONDS);
                    assertThat(key).as("two runs under way; stderr: %s", stderr()).isNotNull();
                    for (WatchEvent<?> e : key.pollEvents()) {
                        String name = String.valueOf(e.context());
                        if (name.endsWith(ResultsFolder.INCOMPLETE_SUFFIX)) {
                            testing.add(name);
                        }
                    }
                    key.reset();
                }
                Process kill = new ProcessBuilder("kill", "-INT", String.valueOf(child.pid())).start();
                assertThat(kill.waitFor(10, TimeUnit.SECONDS)).isTrue();
                assertThat(child.waitFor(60, TimeUnit.SECONDS)).as("the batch ends after SIGINT").isTrue();
            } finally {
                child.descendants().forEach(ProcessHandle::destroyForcibly);
                child.destroyForcibly();
                child.waitFor(10, TimeUnit.SECONDS);
            }
        }
        assertThat(child.exitValue()).as(stderr()).isEqualTo(130);
        assertThat(Files.readString(dir.resolve("stdout.txt")).strip())
                .isEqualTo(out.resolve(BatchIndex.CSV).toAbsolutePath().toString());
        List<Map<String, String>> rows = IndexRows.all(out.resolve(BatchIndex.CSV));
        assertThat(rows).as("the two runs in progress; the other two never started").hasSize(2)
                .allMatch(r -> r.get("outcome").equals("INTERRUPTED"));
        assertThat(rows.stream().map(r -> r.get("run"))).containsExactly("0", "1");
        for (Map<String, String> r : rows) {
            Path folder = out.resolve(r.get("folder"));
            assertThat(folder).isDirectory();
            var summary = JsonParser.parseString(Files.readString(folder.resolve("summary.json"))).getAsJsonObject();
            assertThat(summary.get("outcome").getAsString()).isEqualTo("INTERRUPTED");
        }
        try (var s = Files.list(out)) {
            assertThat(s.map(p -> p.getFileName().toString())).noneMatch(n -> n.endsWith(ResultsFolder.INCOMPLETE_SUFFIX));
        }
        assertThat(stderr().lines()).last().asString().isEqualTo("run 2/4 · 0 running · 0 failed");
    }

    private String stderr() {
        try {
            return Files.readString(dir.resolve("stderr.txt"));
        } catch (java.io.IOException e) {
            return "(" + e.getMessage() + ")";
        }
    }
}
