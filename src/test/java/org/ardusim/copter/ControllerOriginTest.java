package org.ardusim.copter;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.time.Duration;
import java.util.concurrent.TimeUnit;
import org.ardusim.link.NioLoop;
import org.ardusim.link.TcpClientLink;
import org.ardusim.vehicle.Fleet;
import org.ardusim.vehicle.FleetConfig;
import org.junit.jupiter.api.Test;

/** The origin of local metres moved after connecting, as a real UAV does when its swarm is named. */
class ControllerOriginTest {
    @Test
    void movingTheOriginReexpressesThePositionInTheNewFrame() throws Exception {
        try (Fleet fleet = Fleet.start(FleetConfig.of(1).withBasePort(0).withGpsLockDelayS(0));
             NioLoop loop = new NioLoop("test-link-loop");
             Controller c = new Controller(TcpClientLink.localhost(loop, fleet.port(0)), ControllerConfig.defaults(0))
                     .start()) {
            assertThat(c.awaitReady(Duration.ofSeconds(20))).isTrue();
            Telemetry before = c.telemetry();
            assertThat(before.localEastM()).as("origin = home by default").isCloseTo(0, within(0.5));
            double metresPerDegLon = 111_320 * Math.cos(Math.toRadians(before.latitudeDeg()));
            // an origin 100 m west and 50 m south of the vehicle
            c.setOriginAsync(before.latitudeDeg() - 50 / 111_320.0, before.longitudeDeg() - 100 / metresPerDegLon)
                    .get(5, TimeUnit.SECONDS);
            Telemetry after = c.telemetry();
            assertThat(after.localEastM()).isCloseTo(100, within(1.0));
            assertThat(after.localNorthM()).isCloseTo(50, within(1.0));
        }
    }
}
