package org.ardusim.experiment.realuav;

import static org.assertj.core.api.Assertions.assertThat;

import com.google.gson.JsonParser;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import org.ardusim.experiment.RealUavConfig;
import org.ardusim.experiment.RealUavRunner;
import org.ardusim.experiment.RealUavStartSignal;
import org.ardusim.experiment.RunResult;
import org.ardusim.experiment.output.Outcome;
import org.ardusim.vehicle.Fleet;
import org.ardusim.vehicle.FleetConfig;
import org.ardusim.vehicle.Home;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/** Ctrl-C in flight (the shutdown hook calls stop): protocol stopped, port closed, results marked INTERRUPTED. */
@Timeout(value = 60, unit = TimeUnit.SECONDS)
class RealUavStopTest {
    @TempDir
    Path dir;

    @Test
    void stoppingInFlightWritesResultsMarkedInterrupted() throws Exception {
        PtyBridge.requireSocat();
        Path out = dir.resolve("results");
        int radioPort;
        try (DatagramSocket probe = new DatagramSocket(0, InetAddress.getLoopbackAddress())) {
            radioPort = probe.getLocalPort();
        }
        Path config = Files.writeString(dir.resolve("uav.json"), "{\"uav\": {\"id\": 2, \"serialPort\": \""
                + dir.resolve("ttyV1") + "\", \"broadcast\": \"127.0.0.1\", \"radioPort\": " + radioPort
                + ", \"startNow\": true}, \"missions\": {\"path\": \""
                + Path.of("missions/single-square.waypoints").toAbsolutePath() + "\"}, \"output\": {\"folder\": \""
                + out + "\"}}");
        FleetConfig fc = FleetConfig.of(1).withBasePort(0).withGpsLockDelayS(0)
                .withHomes(List.of(new Home(39.482, -0.346, 0, 0)));
        try (Fleet fleet = Fleet.start(fc);
             PtyBridge pty = PtyBridge.toTcp(dir, "ttyV1", fleet.port(0))) {
            RealUavRunner runner = new RealUavRunner(RealUavConfig.load(config));
            CompletableFuture<RunResult> run = CompletableFuture.supplyAsync(() -> {
                try {
                    return runner.run(RealUavStartSignal.immediate(2));
                } catch (Exception e) {
                    throw new IllegalStateException(e);
                }
            });
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(30);
            while (!fleet.snapshot(0).armed() && System.nanoTime() < deadline) {
                Thread.sleep(50);
            }
            assertThat(fleet.snapshot(0).armed()).as("flying before the stop").isTrue();
            runner.stop("interrupted by a signal (Ctrl-C)");
            RunResult r = run.get(20, TimeUnit.SECONDS);
            assertThat(runner.awaitFinished(Duration.ofSeconds(1))).isTrue();
            assertThat(r.outcome()).isEqualTo(Outcome.INTERRUPTED);
            assertThat(r.reason()).contains("Ctrl-C");
            Path folder = r.folder().orElseThrow();
            assertThat(JsonParser.parseString(Files.readString(folder.resolve("summary.json"))).getAsJsonObject()
                    .get("outcome").getAsString()).isEqualTo("INTERRUPTED");
            assertThat(folder.getFileName().toString()).doesNotEndWith(".incomplete");
        }
        assertThat(Thread.getAllStackTraces().keySet()).noneMatch(t -> t.getName().startsWith("serial-"));
    }
}
