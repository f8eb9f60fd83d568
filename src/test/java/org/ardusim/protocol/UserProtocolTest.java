package org.ardusim.protocol;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.ardusim.experiment.ExperimentException;
import org.ardusim.experiment.ExperimentRunner;
import org.ardusim.experiment.ExperimentState;
import org.ardusim.experiment.RunResult;
import org.ardusim.experiment.config.ExperimentConfig;
import org.ardusim.experiment.output.Outcome;
import org.ardusim.protocol.mission.MissionProtocol;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/** A protocol on the class path with its own META-INF/services entry is found and run like a built-in one. */
class UserProtocolTest {
    @TempDir
    Path out;

    @Test
    void serviceLoaderFindsTheBuiltInAndTheUsersProtocol() {
        assertThat(Protocols.names()).contains(MissionProtocol.NAME, EchoTestProtocol.NAME);
        assertThat(Protocols.byName("TEST-ECHO")).isInstanceOf(EchoTestProtocol.class);
        assertThat(Protocols.byName("mission")).isNotSameAs(Protocols.byName("mission"));
        assertThatThrownBy(() -> Protocols.byName("nope")).hasMessageContaining("unknown protocol 'nope'")
                .hasMessageContaining("mission");
    }

    @Test
    @Timeout(120)
    void usersProtocolRunsWithSetupRadioAndItsOwnResultFile() throws Exception {
        ExperimentConfig config = ExperimentConfig.defaults().withAll(Map.of(
                "protocol.name", EchoTestProtocol.NAME,
                "protocol.options.altitudeM", "4",
                "uavs.count", "3",
                "simulation.speedup", "10",
                "simulation.timeLimitS", "300",
                "output.folder", out.toString()));
        java.util.Set<Thread> before = runThreads();
        ExperimentRunner runner = new ExperimentRunner(config).basePort(0);
        RunResult r = runner.run();

        assertThat(r.outcome()).as(r.reason()).isEqualTo(Outcome.COMPLETED);
        java.util.Set<Thread> after = runThreads();
        after.removeAll(before);
        assertThat(after).as("every thread of the run is stopped when run() returns").isEmpty();
        assertThat(runner.machine().history()).containsSubsequence(ExperimentState.UAVS_CONFIGURED,
                ExperimentState.SETUP_IN_PROGRESS, ExperimentState.READY_FOR_TEST, ExperimentState.TEST_IN_PROGRESS,
                ExperimentState.TEST_FINISHED, ExperimentState.SHUTTING_DOWN);
        Path folder = r.folder().orElseThrow();
        assertThat(Files.readAllLines(folder.resolve("echo.txt"))).hasSize(6);
        assertThat(r.summary().orElseThrow().protocolResult()).isEqualTo("heard 6 pairs");
        assertThat(r.summary().orElseThrow().radio().total().get("sent")).isGreaterThanOrEqualTo(3L);
        assertThat(Files.exists(folder.resolve("missions.kml"))).as("no missions, no missions.kml").isFalse();
    }

    private static final java.util.Set<String> RUN_THREADS = java.util.Set.of("ardusim-physics",
            "ardusim-vehicle-net", "ardusim-link", "radio-medium-delivery");

    /** Threads an experiment starts: protocol threads (uavN-...), the physics, vehicle network, link loop, radio. */
    static java.util.Set<Thread> runThreads() {
        return Thread.getAllStackTraces().keySet().stream().filter(Thread::isAlive)
                .filter(t -> t.getName().matches("uav\\d+-.*") || RUN_THREADS.contains(t.getName()))
                .collect(java.util.stream.Collectors.toCollection(java.util.HashSet::new));
    }

    @Test
    void badProtocolOptionsAreRefusedBeforeAnythingStarts() throws Exception {
        ExperimentConfig config = ExperimentConfig.defaults().withAll(Map.of(
                "protocol.name", EchoTestProtocol.NAME,
                "protocol.options.altitudeM", "-3",
                "output.folder", out.toString()));
        ExperimentRunner runner = new ExperimentRunner(config).basePort(0);
        assertThatThrownBy(runner::run).isInstanceOf(ExperimentException.class)
                .hasMessage("protocol.options of test-echo: altitudeM must be 2..100, got -3.0");
        assertThat(runner.machine().history()).doesNotContain(ExperimentState.STARTING_UAVS);
        try (var files = Files.list(out)) {
            assertThat(files).isEmpty();
        }
    }
}
