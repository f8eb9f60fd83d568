package org.ardusim.sitl;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import org.ardusim.copter.CommandResult;
import org.ardusim.copter.Controller;
import org.ardusim.copter.ControllerConfig;
import org.ardusim.copter.Telemetry;
import org.ardusim.link.NioLoop;
import org.ardusim.link.TcpClientLink;
import org.ardusim.mavlink.CopterMode;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.ardusim.testing.RequiresSitl;
import org.ardusim.testing.Sitl;

/**
 * Three real ArduCopter SITL copters on a base port of their own (each instance its own {@code --base-port}):
 * ready to arm as they publish it, then take-off, goto, land. Skipped, saying so, without a SITL binary.
 */
@RequiresSitl
class SitlIntegrationTest {

    @Test
    @Timeout(value = 240, unit = TimeUnit.SECONDS)
    void threeSitlCoptersTakeOffGoAndLand() throws Exception {
        Path bin = Sitl.binary().orElseThrow();
        SitlOptions o = SitlOptions.of(bin, 3).withBasePort(FakeSitl.freeBase(3))
                .withSpeedup(2).withHomes(List.of(new SitlHome(39.482, -0.346, 10, 0),
                        new SitlHome(39.482, -0.3458, 10, 0), new SitlHome(39.482, -0.3456, 10, 0)));
        List<Controller> cs = new ArrayList<>();
        // closing order: Controllers, then the loop, then SITL
        try (SitlLauncher sitl = SitlLauncher.start(o); NioLoop loop = new NioLoop("sitl-test-loop")) {
            for (SitlInstance s : sitl.instances()) {
                assertThat(s.port()).isEqualTo(o.basePort() + 10 * s.index());
                cs.add(new Controller(TcpClientLink.localhost(loop, s.port()), ControllerConfig.defaults(s.index()))
                        .start());
            }
            for (Controller c : cs) {
                assertThat(c.awaitLinkUp(Duration.ofSeconds(60))).isTrue();
                CommandResult ready = c.waitUntil(Telemetry::readyToArm, Duration.ofSeconds(120), "ready to arm");
                assertThat(ready.ok()).as("%s: %s", ready, c.telemetry().readiness().why()).isTrue();
            }
            List<CompletableFuture<CommandResult>> flights = new ArrayList<>();
            for (Controller c : cs) {
                double lat = c.telemetry().latitudeDeg() + 30 / 111_000.0;
                double lon = c.telemetry().longitudeDeg();
                flights.add(c.setModeAsync(CopterMode.GUIDED)
                        .thenCompose(r -> r.ok() ? c.armAsync() : CompletableFuture.completedFuture(r))
                        .thenCompose(r -> r.ok() ? c.takeOffAsync(10) : CompletableFuture.completedFuture(r))
                        .thenCompose(r -> r.ok() ? c.moveToAsync(lat, lon, 10, true)
                                : CompletableFuture.completedFuture(r))
                        .thenCompose(r -> r.ok() ? c.landAsync() : CompletableFuture.completedFuture(r))
                        .thenCompose(r -> r.ok() ? c.waitUntilAsync(t -> !t.armed(), Duration.ofSeconds(90), "landed")
                                : CompletableFuture.completedFuture(r)));
            }
            for (CompletableFuture<CommandResult> f : flights) {
                CommandResult r = f.get(200, TimeUnit.SECONDS);
                assertThat(r.ok()).as("%s", r).isTrue();
            }
            cs.forEach(Controller::close);
        }
    }
}
