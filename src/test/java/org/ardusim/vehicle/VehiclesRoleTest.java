package org.ardusim.vehicle;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.nio.charset.StandardCharsets;
import org.ardusim.cli.Main;
import org.junit.jupiter.api.Test;

/** The `vehicles` role's error paths (its normal run lasts until Ctrl-C). */
class VehiclesRoleTest {
    private static int run(ByteArrayOutputStream err, String... args) {
        PrintStream old = System.err;
        try (PrintStream p = new PrintStream(err, true, StandardCharsets.UTF_8)) {
            System.setErr(p);
            return Main.execute(args);
        } finally {
            System.setErr(old);
        }
    }

    @Test
    void portInUseIsOneLineAndExitStatusOne() throws Exception {
        try (ServerSocket taken = new ServerSocket(0, 1, InetAddress.getByName("127.0.0.1"))) {
            ByteArrayOutputStream err = new ByteArrayOutputStream();
            int rc = run(err, "vehicles", "--count", "1", "--base-port", Integer.toString(taken.getLocalPort()));
            String text = err.toString(StandardCharsets.UTF_8);
            assertThat(rc).isEqualTo(1);
            assertThat(text).contains("127.0.0.1:" + taken.getLocalPort()).contains("in use");
            assertThat(text).doesNotContain("Exception").doesNotContain("\tat ");
        }
    }

    @Test
    void badArgumentsAreUsageErrors() {
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        assertThat(run(err, "vehicles", "--count", "0")).isEqualTo(Main.EXIT_USAGE);
        assertThat(err.toString(StandardCharsets.UTF_8)).contains("count");
        err.reset();
        assertThat(run(err, "vehicles", "--home", "north,east")).isEqualTo(Main.EXIT_USAGE);
        assertThat(err.toString(StandardCharsets.UTF_8)).contains("LAT,LON");
    }
}
