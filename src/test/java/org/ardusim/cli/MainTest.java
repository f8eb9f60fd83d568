package org.ardusim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import picocli.CommandLine;

class MainTest {
    private static final List<String> ROLES = List.of("gui", "run", "batch", "vehicles", "uav", "companion");

    private static Captured run(String... args) {
        return Captured.run(args);
    }

    @Test
    void helpListsEveryRole() {
        Captured o = run("--help");
        assertThat(o.code()).isZero();
        for (String role : ROLES) {
            assertThat(o.out()).contains("  " + role + " ");
        }
    }

    @Test
    void versionNamesTheProject() {
        Captured o = run("--version");
        assertThat(o.code()).isZero();
        assertThat(o.out()).startsWith("ArduSim ").doesNotContain("unknown");
    }

    @ParameterizedTest
    @ValueSource(strings = {"gui", "run", "batch", "vehicles", "uav", "companion"})
    void everyRoleAnswersHelpAndVersion(String role) {
        Captured help = run(role, "--help");
        assertThat(help.code()).isZero();
        assertThat(help.out()).contains("Usage: ardusim " + role);
        Captured version = run(role, "--version");
        assertThat(version.code()).isZero();
        assertThat(version.out()).startsWith("ArduSim ");
    }

    @Test
    void rolesNotBuiltYetSaySoAndNeverExitZero() {
        CommandLine cli = new CommandLine(new Main());
        for (String role : ROLES) {
            Object command = cli.getSubcommands().get(role).getCommand();
            if (command instanceof NotYetImplemented) {
                Captured o = run(role);
                assertThat(o.code()).as(role).isEqualTo(Main.EXIT_USAGE);
                assertThat(o.err()).as(role).contains("not implemented yet");
            }
        }
    }

    @Test
    void unknownOptionIsAUsageErrorWithAReason() {
        Captured o = run("--no-such-option");
        assertThat(o.code()).isEqualTo(Main.EXIT_USAGE);
        assertThat(o.err()).contains("Unknown option: '--no-such-option'");
    }
}
