package org.ardusim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import org.ardusim.experiment.PortRule;
import org.ardusim.experiment.config.Backend;
import org.ardusim.experiment.config.ExperimentConfig;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import picocli.CommandLine;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Model.OptionSpec;

/**
 * One set of experiment flags for {@code run}, {@code batch} and {@code gui}: the same names everywhere, each
 * setting its key, {@code --base-port} pinning; a bad value is one line and exit 2 in every role, before
 * anything starts (for {@code gui}, before any window: these run without a display).
 */
class ExperimentFlagsTest {
    @TempDir
    Path dir;

    private static Set<String> optionNames(CommandSpec spec) {
        Set<String> names = new TreeSet<>();
        for (OptionSpec o : spec.options()) {
            names.addAll(List.of(o.names()));
        }
        return names;
    }

    private static CommandSpec role(String name) {
        return new CommandLine(new Main()).getSubcommands().get(name).getCommandSpec();
    }

    private static ExperimentFlags parse(String... args) {
        ExperimentFlags f = new ExperimentFlags();
        new CommandLine(f).parseArgs(args);
        return f;
    }

    @Test
    void runBatchAndGuiTakeTheSameExperimentFlagsAndOnlyBatchGoesWithoutConfig() {
        Set<String> flags = optionNames(CommandSpec.forAnnotatedObject(new ExperimentFlags()));
        assertThat(flags).contains("--missions", "--uavs", "--protocol", "--backend", "--sitl", "--speedup", "--seed",
                "--set", "--base-port", "--output", "--time-limit");
        for (String role : List.of("run", "batch", "gui")) {
            assertThat(optionNames(role(role))).as(role).containsAll(flags);
        }
        assertThat(optionNames(role("run"))).contains("--config");
        assertThat(optionNames(role("gui"))).contains("--config");
        assertThat(optionNames(role("batch"))).as("the batch file names its base").doesNotContain("--config");
    }

    @Test
    void everyFlagSetsItsKeyAndLaterSetsWin() throws Exception {
        ExperimentFlags f = parse("--uavs", "3", "--backend", "sitl", "--sitl", "/opt/arducopter", "--protocol",
                "mbcap", "--missions", "missions/ten", "--output", "out", "--speedup", "4", "--seed", "9",
                "--time-limit", "60", "--set", "radio.model=FIXED_RANGE", "--set", "simulation.seed=11");
        assertThat(f.overrides()).containsExactly(Map.entry("uavs.count", "3"), Map.entry("uavs.backend", "sitl"),
                Map.entry("uavs.sitlBinary", "/opt/arducopter"), Map.entry("protocol.name", "mbcap"),
                Map.entry("missions.path", "missions/ten"), Map.entry("output.folder", "out"),
                Map.entry("simulation.speedup", "4"), Map.entry("simulation.seed", "11"),
                Map.entry("simulation.timeLimitS", "60"), Map.entry("radio.model", "FIXED_RANGE"));
        ExperimentConfig c = f.applyTo(ExperimentConfig.defaults());
        assertThat(c.uavs().count()).isEqualTo(3);
        assertThat(c.uavs().backend()).isEqualTo(Backend.SITL);
        assertThat(c.simulation().seed()).isEqualTo(11);
        assertThat(c.isExplicit("uavs.count")).isTrue();
    }

    @Test
    void theBasePortFlagSetsTheKeyAndPinsItWhileWithoutItTheRunLooksForAFreeBlock() throws Exception {
        ExperimentFlags pinned = parse("--base-port", "34000");
        assertThat(pinned.overrides()).containsEntry("uavs.basePort", "34000");
        assertThat(pinned.portRule()).isEqualTo(PortRule.PINNED);
        ExperimentFlags searching = parse("--set", "uavs.basePort=34000");
        assertThat(searching.applyTo(ExperimentConfig.defaults()).uavs().basePort()).isEqualTo(34000);
        assertThat(searching.portRule()).isEqualTo(PortRule.NEXT_FREE_BLOCK);
        assertThat(parse().portRule()).isEqualTo(PortRule.NEXT_FREE_BLOCK);
    }

    @ParameterizedTest
    @ValueSource(strings = {"run", "batch", "gui"})
    void aBadValueIsOneLineAndExitTwoInEveryRole(String role) throws Exception {
        Path batch = Files.writeString(dir.resolve("sweep.json"), "{\"vary\": {\"radio.model\": [\"UNRESTRICTED\"]}}");
        List<String> first = role.equals("batch") ? List.of(role, batch.toString()) : List.of(role);
        Map<List<String>, String> cases = Map.of(
                List.of("--uavs", "0"), "uavs.count must be 1..5000, got 0",
                List.of("--speedup", "fast"), "simulation.speedup must be a number (×), got 'fast'",
                List.of("--base-port", "abc"), "Invalid value for option '--base-port': 'abc' is not an int",
                List.of("--base-port", "70000"), "--base-port must be 0..65535, got 70000",
                List.of("--mission", "missions/ten"), "did you mean --missions?",
                List.of("--set", "radio.rnageM=3"), "did you mean 'radio.rangeM'?",
                List.of("--set", "noequals"), "--set needs KEY=VALUE, got 'noequals'");
        for (var c : cases.entrySet()) {
            String[] args = java.util.stream.Stream.concat(first.stream(), c.getKey().stream()).toArray(String[]::new);
            Captured o = Captured.run(args);
            assertThat(o.code()).as("%s", List.of(args)).isEqualTo(Main.EXIT_USAGE);
            assertThat(o.err().lines()).as("%s", List.of(args)).hasSize(1);
            assertThat(o.err()).as("%s", List.of(args)).startsWith("ardusim " + role + ": ").contains(c.getValue())
                    .doesNotContain("\tat ").doesNotContain("Exception");
        }
    }

    @Test
    void theGuiRefusesAMissingConfigurationFileOrMissionFolderBeforeAnyWindow() {
        Captured noFile = Captured.run("gui", "--config", dir.resolve("none.json").toString());
        assertThat(noFile.code()).isEqualTo(Main.EXIT_USAGE);
        assertThat(noFile.err().lines()).containsExactly("ardusim gui: " + dir.resolve("none.json")
                + ": no such configuration file");
        Captured noMissions = Captured.run("gui", "--missions", dir.resolve("nowhere").toString());
        assertThat(noMissions.code()).isEqualTo(Main.EXIT_USAGE);
        assertThat(noMissions.err().lines()).containsExactly("ardusim gui: missions.path: no such file or folder: "
                + dir.resolve("nowhere"));
    }

    @Test
    void aBatchFlagOnAKeyTheSweepVariesIsRefusedInOneLine() throws Exception {
        Path batch = Files.writeString(dir.resolve("sweep.json"), "{\"vary\": {\"uavs.count\": [1, 2]}}");
        Captured o = Captured.run("batch", batch.toString(), "--uavs", "3");
        assertThat(o.code()).isEqualTo(Main.EXIT_USAGE);
        assertThat(o.err().lines()).containsExactly("ardusim batch: " + batch
                + ": uavs.count is varied by the batch file and set on the command line: keep one of them");
    }
}
