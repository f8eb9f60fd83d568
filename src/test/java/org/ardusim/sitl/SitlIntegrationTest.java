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
import org.ardusim.copter.CopterListener;
import org.ardusim.link.NioLoop;
import org.ardusim.link.TcpClientLink;
import org.ardusim.mavlink.CopterMode;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.condition.EnabledIfEnvironmentVariable;

/** Three real ArduCopter SITL copters: take-off, goto, land. Runs only when ARDUSIM_SITL names a binary. */
@Tag("sitl")
@EnabledIfEnvironmentVariable(named = SitlBinary.ENV, matches = ".+",
        disabledReason = "no SITL binary: set ARDUSIM_SITL=/path/to/arducopter to fly 3 real SITL copters")
class SitlIntegrationTest {

    @Test
    @Timeout(value = 240, unit = TimeUnit.SECONDS)
    void threeSitlCoptersTakeOffGoAndLand() throws Exception {
        Path bin = SitlBinary.locate(null, null, System.getenv(), Path.of("."));
        Path parm = Path.of("sitl", "copter.parm").toAbsolutePath();
        SitlOptions o = SitlOptions.of(bin, 3).withBasePort(FakeSitl.freeBase(3)).withDefaults(List.of(parm))
                .withSpeedup(2).withHomes(List.of(new SitlHome(39.482, -0.346, 10, 0),
                        new SitlHome(39.482, -0.3458, 10, 0), new SitlHome(39.482, -0.3456, 10, 0)));
        List<Controller> cs = new ArrayList<>();
        // closing order: Controllers, then the loop, then SITL
        try (SitlLauncher sitl = SitlLauncher.start(o); NioLoop loop = new NioLoop("sitl-test-loop")) {
            List<CompletableFuture<Void>> gps = new ArrayList<>();
            for (SitlInstance s : sitl.instances()) {
                CompletableFuture<Void> usingGps = new CompletableFuture<>();
                Controller c = new Controller(TcpClientLink.localhost(loop, s.port()),
                        ControllerConfig.defaults(s.index()));
                c.addListener(new CopterListener() {
                    @Override
                    public void onStatusText(int uavId, int severity, String text) {
                        if (text.contains("using GPS")) {
                            usingGps.complete(null);
                        }
                    }
                });
                cs.add(c.start());
                gps.add(usingGps);
            }
            for (int i = 0; i < cs.size(); i++) {
                Controller c = cs.get(i);
                assertThat(c.awaitLinkUp(Duration.ofSeconds(60))).isTrue();
                gps.get(i).get(120, TimeUnit.SECONDS);
                assertThat(c.awaitReady(Duration.ofSeconds(30))).isTrue();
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
