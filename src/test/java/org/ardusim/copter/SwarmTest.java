package org.ardusim.copter;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.ardusim.link.NioLoop;
import org.ardusim.link.TcpClientLink;
import org.ardusim.mavlink.CopterMode;
import org.ardusim.vehicle.Fleet;
import org.ardusim.vehicle.FleetConfig;
import org.ardusim.vehicle.Home;
import org.ardusim.time.ExperimentClock;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * 200 Controllers on 200 embedded vehicles in one JVM, all on one link loop: every UAV takes off, flies to a
 * point and lands (async API, no protocol threads); afterwards no thread or socket is left behind.
 */
class SwarmTest {
    /** 200 in the suite; {@code -Dardusim.swarm=1000} for a manual scale run. */
    static final int N = Integer.getInteger("ardusim.swarm", 200);
    static final double SPEEDUP = Double.parseDouble(System.getProperty("ardusim.swarm.speedup", "10"));

    @Test
    @Timeout(value = 300, unit = TimeUnit.SECONDS)
    void twoHundredCoptersTakeOffFlyAndLandWithoutLeaks() throws Exception {
        warmUp();
        int threadsBefore = liveThreads();
        long socketsBefore = openSockets();

        List<Controller> controllers = new ArrayList<>();
        List<CompletableFuture<CommandResult>> flights = new ArrayList<>();
        List<String> failures = new ArrayList<>();
        try (Fleet fleet = Fleet.start(FleetConfig.of(N).withBasePort(0).withGpsLockDelayS(0)
                .withHomes(FleetConfig.line(Home.DEFAULT, N, 8)), ExperimentClock.scaled(SPEEDUP));
             NioLoop loop = new NioLoop("swarm-link-loop")) {
            for (int i = 0; i < N; i++) {
                Controller c = new Controller(TcpClientLink.localhost(loop, fleet.port(i)),
                        ControllerConfig.defaults(i)).start();
                controllers.add(c);
            }
            for (Controller c : controllers) {
                flights.add(c.readyAsync().thenCompose(x -> fly(c)));
            }
            long t0 = System.nanoTime();
            CompletableFuture.allOf(flights.toArray(CompletableFuture[]::new)).get(120, TimeUnit.SECONDS);
            System.out.printf("SWARM %d UAVs flown in %.1f s wall at speed-up %.0f; link loop max timer lag %.0f ms"
                    + "; fleet %s%n", N, (System.nanoTime() - t0) / 1e9, SPEEDUP, loop.maxTimerLagNanos() / 1e6,
                    fleet.stats());
            for (int i = 0; i < N; i++) {
                CommandResult r = flights.get(i).join();
                if (!r.ok()) {
                    failures.add("UAV " + i + ": " + r);
                }
            }
            assertThat(failures).isEmpty();
            for (Controller c : controllers) {
                Telemetry t = c.telemetry();
                assertThat(t.armed()).isFalse();
                assertThat(t.localNorthM()).isCloseTo(30, org.assertj.core.data.Offset.offset(3.0));
            }
            assertThat(loop.registeredChannels()).isEqualTo(N);
            controllers.forEach(Controller::close);
        }
        assertThat(liveThreads()).as("threads after close").isLessThanOrEqualTo(threadsBefore);
        if (openSockets() > socketsBefore) {
            System.out.println("SOCKETS " + describeSockets());
        }
        assertThat(openSockets()).as("sockets after close").isLessThanOrEqualTo(socketsBefore);
    }

    /** One small round first, so sockets and threads the JDK creates once per JVM are in the baseline. */
    static void warmUp() throws Exception {
        try (Fleet fleet = Fleet.start(FleetConfig.of(1).withBasePort(0).withGpsLockDelayS(0));
             NioLoop loop = new NioLoop("swarm-link-warmup");
             Controller c = new Controller(TcpClientLink.localhost(loop, fleet.port(0)), ControllerConfig.defaults(0))
                     .start()) {
            assertThat(c.awaitReady(Duration.ofSeconds(20))).isTrue();
        }
    }

    /** GUIDED, arm, take off to 10 m, go 30 m north, land, wait for the disarm. */
    static CompletableFuture<CommandResult> fly(Controller c) {
        Telemetry t0 = c.telemetry();
        double lat = t0.latitudeDeg() + 30 / 111_000.0;
        double lon = t0.longitudeDeg();
        return step(c.setModeAsync(CopterMode.GUIDED), c::armAsync)
                .thenCompose(r -> !r.ok() ? done(r) : c.takeOffAsync(10))
                .thenCompose(r -> !r.ok() ? done(r) : c.moveToAsync(lat, lon, 10, true))
                .thenCompose(r -> !r.ok() ? done(r) : c.landAsync())
                .thenCompose(r -> !r.ok() ? done(r)
                        : c.waitUntilAsync(t -> !t.armed(), Duration.ofSeconds(100), "landed"));
    }

    static CompletableFuture<CommandResult> step(CompletableFuture<CommandResult> first,
                                                 java.util.function.Supplier<CompletableFuture<CommandResult>> next) {
        return first.thenCompose(r -> !r.ok() ? done(r) : next.get());
    }

    static CompletableFuture<CommandResult> done(CommandResult r) {
        return CompletableFuture.completedFuture(r);
    }

    static int liveThreads() throws InterruptedException {
        // give just-stopped threads the chance to finish dying (join is done by close(); this is a bound)
        for (int i = 0; i < 50; i++) {
            if (Thread.getAllStackTraces().keySet().stream().noneMatch(t -> t.getName().startsWith("swarm-link")
                    || t.getName().startsWith("ardusim-"))) {
                break;
            }
            Thread.sleep(20);
        }
        return (int) Thread.getAllStackTraces().keySet().stream().filter(Thread::isAlive).count();
    }

    static String describeSockets() throws IOException {
        StringBuilder sb = new StringBuilder();
        try (Stream<Path> fds = Files.list(Path.of("/proc/self/fd"))) {
            for (Path p : (Iterable<Path>) fds::iterator) {
                try {
                    String l = Files.readSymbolicLink(p).toString();
                    if (l.startsWith("socket:")) {
                        sb.append(l).append(' ');
                    }
                } catch (IOException e) {
                    // gone
                }
            }
        }
        for (String f : new String[] {"/proc/net/tcp", "/proc/net/tcp6", "/proc/net/unix"}) {
            sb.append('\n').append(f).append('\n');
            Files.readAllLines(Path.of(f)).stream().limit(30).forEach(l -> sb.append(l).append('\n'));
        }
        return sb.toString();
    }

    static long openSockets() throws IOException {
        try (Stream<Path> fds = Files.list(Path.of("/proc/self/fd"))) {
            return fds.filter(p -> {
                try {
                    return Files.readSymbolicLink(p).toString().startsWith("socket:");
                } catch (IOException e) {
                    return false;
                }
            }).count();
        }
    }
}
