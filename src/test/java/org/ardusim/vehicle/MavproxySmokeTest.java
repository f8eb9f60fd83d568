package org.ardusim.vehicle;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * MAVProxy, non-interactive, against one vehicle: it must see the mode and download every parameter. MAVProxy is the
 * mavproxy.py beside the interpreter of {@link PythonClients}; when it cannot run the test is skipped, saying so,
 * except on CI (CI=true), where it fails ({@code .ci/run} installs MAVProxy).
 */
class MavproxySmokeTest {
    @Test
    void mavproxyReadsTheModeAndTheParameters(@TempDir Path dir) throws Exception {   // its logs, removed after
        Path mavproxy = PythonClients.requireMavproxy();
        String py = PythonClients.python();
        try (FleetHarness h = new FleetHarness()) {
            Fleet f = h.start(1, 1);
            Path log = dir.resolve("out.txt");
            Process p = new ProcessBuilder(py, mavproxy.toString(), "--master", "tcp:127.0.0.1:" + f.port(0),
                    "--non-interactive", "--nowait", "--state-basedir", dir.toString(),
                    "--default-modules", "link,param,mode")
                    .directory(dir.toFile()).redirectErrorStream(true).redirectOutput(log.toFile()).start();
            try {
                int n = org.ardusim.vehicle.param.ParamTable.standard().size();
                long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
                String out = "";
                while (System.nanoTime() < deadline && p.isAlive()) {
                    out = Files.readString(log, StandardCharsets.UTF_8);
                    if (out.contains("Received " + n + " parameters") && out.contains("Mode STABILIZE")) {
                        break;
                    }
                    p.waitFor(200, TimeUnit.MILLISECONDS); // wait for output, or for MAVProxy to exit
                }
                assertThat(out).as("MAVProxy output").contains("Mode STABILIZE").contains("Received " + n + " parameters");
            } finally {
                p.destroy();
                if (!p.waitFor(10, TimeUnit.SECONDS)) {
                    p.destroyForcibly().waitFor(10, TimeUnit.SECONDS);
                }
            }
        }
    }
}
