package org.ardusim.vehicle;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.File;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;

/**
 * A GCS nobody here wrote: pymavlink flies one copter of a fleet (src/test/python/vehicle/interop.py). The
 * interpreter is $ARDUSIM_PYTHON, else .venv/bin/python at the repository root; without pymavlink the test is
 * skipped, saying so, except on CI (CI=true), where it fails.
 */
class PymavlinkInteropTest {
    static String python() {
        String env = System.getenv("ARDUSIM_PYTHON");
        if (env != null && !env.isBlank()) {
            return env;
        }
        Path venv = Paths.get("").toAbsolutePath().resolve(".venv/bin/python");
        return Files.isExecutable(venv) ? venv.toString() : null;
    }

    static boolean hasPymavlink(String py) {
        if (py == null) {
            return false;
        }
        try {
            Process p = new ProcessBuilder(py, "-c", "import pymavlink").redirectErrorStream(true).start();
            return p.waitFor(60, TimeUnit.SECONDS) && p.exitValue() == 0;
        } catch (Exception e) {
            return false;
        }
    }

    static void requirePymavlink(String py) {
        if (!hasPymavlink(py)) {
            String why = "pymavlink not available (set ARDUSIM_PYTHON or create .venv with pymavlink; tried "
                    + (py == null ? "no interpreter" : py) + ")";
            if ("true".equalsIgnoreCase(System.getenv("CI"))) {
                throw new AssertionError(why + " — required on CI");
            }
            Assumptions.abort(why);
        }
    }

    @Test
    void pymavlinkFliesOneCopterOfAFleet() throws Exception {
        String py = python();
        requirePymavlink(py);
        try (FleetHarness h = new FleetHarness()) {
            Fleet f = h.start(3, 10);
            Path script = Paths.get("src/test/python/vehicle/interop.py").toAbsolutePath();
            File log = File.createTempFile("interop", ".log");
            log.deleteOnExit();
            Process p = new ProcessBuilder(py, script.toString(), Integer.toString(f.port(1)), "2")
                    .redirectErrorStream(true).redirectOutput(log).start();
            boolean done = p.waitFor(180, TimeUnit.SECONDS);
            if (!done) {
                p.destroyForcibly().waitFor(10, TimeUnit.SECONDS);
            }
            String out = Files.readString(log.toPath(), StandardCharsets.UTF_8);
            assertThat(done).as("interop.py finished in time:\n" + out).isTrue();
            assertThat(p.exitValue()).as("interop.py output:\n" + out).isZero();
            assertThat(out).contains("OK");
        }
    }
}
