package org.ardusim.vehicle;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Paths;
import org.junit.jupiter.api.Test;

/**
 * A GCS nobody here wrote: pymavlink flies one copter of a fleet (src/test/python/vehicle/interop.py), in the Python
 * environment of {@link PythonClients} (skipped without pymavlink, saying so, except on CI, where it fails).
 */
class PymavlinkInteropTest {
    @Test
    void pymavlinkFliesOneCopterOfAFleet() throws Exception {
        String py = PythonClients.requireModule("pymavlink", "pymavlink");
        try (FleetHarness h = new FleetHarness()) {
            Fleet f = h.start(3, 10);
            PythonClients.Run r = PythonClients.run(py, Paths.get("src/test/python/vehicle/interop.py").toAbsolutePath(),
                    180, Integer.toString(f.port(1)), "2");
            assertThat(r.exit()).as("interop.py finished in time and succeeded:\n" + r.output()).isZero();
            assertThat(r.output()).contains("OK");
        }
    }
}
