package org.ardusim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import picocli.CommandLine;

class MainTest {
    private static final List<String> ROLES = List.of("gui", "run", "batch", "vehicles", "uav", "companion");

    private record Outcome(int code, String out, String err) {
    }

    private static Outcome run(String... args) {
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

    @Test
    void helpListsEveryRole() {
        Outcome o = run("--help");
        assertThat(o.code()).isZero();
        for (String role : ROLES) {
            assertThat(o.out()).contains("  " + role + " ");
        }
    }

    @Test
    void versionNamesTheProject() {
        Outcome o = run("--version");
        assertThat(o.code()).isZero();
        assertThat(o.out()).startsWith("ArduSim ").doesNotContain("unknown");
    }

    @ParameterizedTest
    @ValueSource(strings = {"gui", "run", "batch", "vehicles", "uav", "companion"})
    void everyRoleAnswersHelpAndVersion(String role) {
        Outcome help = run(role, "--help");
        assertThat(help.code()).isZero();
        assertThat(help.out()).contains("Usage: ardusim " + role);
        Outcome version = run(role, "--version");
        assertThat(version.code()).isZero();
        assertThat(version.out()).startsWith("ArduSim ");
    }

    @Test
    void rolesNotBuiltYetSaySoAndNeverExitZero() {
        CommandLine cli = new CommandLine(new Main());
        for (String role : ROLES) {
            Object command = cli.getSubcommands().get(role).getCommand();
            if (command instanceof NotYetImplemented) {
                Outcome o = run(role);
                assertThat(o.code()).as(role).isEqualTo(Main.EXIT_USAGE);
                assertThat(o.err()).as(role).contains("not implemented yet");
            }
        }
    }

    @Test
    void unknownOptionIsAUsageErrorWithAReason() {
        Outcome o = run("--no-such-option");
        assertThat(o.code()).isEqualTo(Main.EXIT_USAGE);
        assertThat(o.err()).contains("Unknown option: '--no-such-option'");
    }
}
