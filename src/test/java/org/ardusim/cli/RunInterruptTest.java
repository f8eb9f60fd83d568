package org.ardusim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.google.gson.JsonParser;
import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import org.ardusim.testing.Sigint;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.condition.EnabledOnOs;
import org.junit.jupiter.api.condition.OS;
import org.junit.jupiter.api.io.TempDir;

/**
 * Ctrl-C: SIGINT to a real {@code ardusim run} process (a JVM on the test class path) in the middle of its test
 * leaves a complete results folder marked INTERRUPTED, exit code 130, and no process behind.
 */
@EnabledOnOs({OS.LINUX, OS.MAC})
class RunInterruptTest {
    @TempDir
    Path out;

    @Test
    @Timeout(120)
    void sigintMidRunWritesResultsMarkedInterruptedAndLeavesNoProcess() throws Exception {
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        ProcessBuilder pb = new ProcessBuilder(Sigint.receivable(List.of(java, "-cp",
                System.getProperty("java.class.path"), "org.ardusim.cli.Main", "run", "--missions", "missions/ten",
                "--uavs", "3", "--speedup", "2", "--base-port", "0", "--status-every", "0.1", "--output",
                out.toString())));
        pb.redirectOutput(out.resolve("stdout.txt").toFile());
        Process child = pb.start();
        try {
            BlockingQueue<String> err = new LinkedBlockingQueue<>();
            Thread reader = new Thread(() -> {
                try (BufferedReader r = new BufferedReader(
                        new InputStreamReader(child.getErrorStream(), StandardCharsets.UTF_8))) {
                    for (String l; (l = r.readLine()) != null; ) {
                        err.add(l);
                    }
                } catch (java.io.IOException ignored) {
                    // the child is gone
                }
            }, "child-stderr");
            reader.setDaemon(true);
            reader.start();
            List<String> seen = new ArrayList<>();
            // wait for a progress line of the running test (flying), not a sleep
            while (true) {
                String line = err.poll(90, TimeUnit.SECONDS);
                assertThat(line).as("child stderr so far: %s", seen).isNotNull();
                seen.add(line);
                if (line.startsWith("TEST_IN_PROGRESS  t=") && !line.contains("flying 0/")) {
                    break;
                }
            }
            List<ProcessHandle> descendants = child.descendants().toList();
            assertThat(descendants).as("the embedded backend starts no process").isEmpty();
            Process kill = new ProcessBuilder("kill", "-INT", String.valueOf(child.pid())).start();
            assertThat(kill.waitFor(10, TimeUnit.SECONDS)).isTrue();
            assertThat(child.waitFor(60, TimeUnit.SECONDS)).as("child ends after SIGINT").isTrue();
            assertThat(child.exitValue()).isEqualTo(130);
            reader.join(10_000);
            seen.addAll(err);
            assertThat(seen).anyMatch(l -> l.startsWith("ardusim run: INTERRUPTED"));

            String printed = Files.readString(out.resolve("stdout.txt")).trim();
            Path folder = Path.of(printed);
            assertThat(folder).isDirectory();
            assertThat(folder.getFileName().toString()).doesNotEndWith(".incomplete");
            var summary = JsonParser.parseString(Files.readString(folder.resolve("summary.json"))).getAsJsonObject();
            assertThat(summary.get("outcome").getAsString()).isEqualTo("INTERRUPTED");
            assertThat(Files.readAllLines(folder.resolve("report.txt")).get(0)).contains("INTERRUPTED")
                    .contains("PARTIAL");
            for (int i = 0; i < 3; i++) {
                assertThat(Files.readAllLines(folder.resolve("path_" + i + ".csv")).size()).isGreaterThan(2);
            }
            assertThat(descendants).noneMatch(ProcessHandle::isAlive);
        } finally {
            child.descendants().forEach(ProcessHandle::destroyForcibly);
            child.destroyForcibly();
            child.waitFor(10, TimeUnit.SECONDS);
        }
    }
}
