package org.ardusim.vehicle;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Paths;
import org.junit.jupiter.api.Test;

/**
 * MAVSDK (the native {@code mavsdk} 4.x Python binding) flies one embedded vehicle over TCP
 * (src/test/python/vehicle/mavsdk_flight.py): telemetry, parameters get/set, health_all_ok and is_armable through
 * the readiness signals, a mission_raw upload (take-off, 3 waypoints), arm, start, is_mission_finished, return
 * (action RTL), landed state ON_GROUND and the disarm. The vehicle runs at speed-up 10 and becomes ready 20 vehicle seconds after boot, so the
 * script meets it not ready yet. Skipped without MAVSDK, saying so, except on CI (CI=true), where it fails.
 */
class MavsdkFlightTest {
    private static final double SPEEDUP = 10;

    @Test
    void mavsdkFliesAMissionToItsEndAndLands() throws Exception {
        String py = PythonClients.requireModule("mavsdk.plugins.mission_raw", "'mavsdk>=4.1,<5'");
        try (FleetHarness h = new FleetHarness()) {
            Fleet f = h.start(1, SPEEDUP, 20);
            PythonClients.Run r = PythonClients.run(py,
                    Paths.get("src/test/python/vehicle/mavsdk_flight.py").toAbsolutePath(), 180,
                    Integer.toString(f.port(0)), Double.toString(SPEEDUP));
            assertThat(r.exit()).as("mavsdk_flight.py finished in time and succeeded:\n" + r.output()).isZero();
            assertThat(r.output()).contains("mission finished").contains("landed state ON_GROUND")
                    .contains("landed and disarmed").contains("OK");
        }
    }
}
