package org.ardusim.cli;

import java.io.IOException;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import org.ardusim.time.ExperimentClock;
import org.ardusim.vehicle.Fleet;
import org.ardusim.vehicle.FleetConfig;
import org.ardusim.vehicle.Home;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** The {@code vehicles} role: a fleet of embedded virtual ArduCopters for any GCS, until Ctrl-C. */
@Command(name = "vehicles", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = "Start a fleet of embedded virtual ArduCopters that any ground station can connect to "
                + "(vehicle i on TCP 127.0.0.1:BASE+10*i, MAVLink system i+1). Runs until Ctrl-C.")
final class VehiclesCommand implements Callable<Integer> {
    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Option(names = "--count", defaultValue = "1", description = "Number of vehicles (default ${DEFAULT-VALUE}).")
    int count;

    @Option(names = "--home", defaultValue = "39.482,-0.346,10,0",
            description = "Home of vehicle 0 as LAT,LON[,ALT[,HDG]] (default ${DEFAULT-VALUE}).")
    String home;

    @Option(names = "--spacing", defaultValue = "5",
            description = "Distance in metres between consecutive vehicles' homes, eastward (default ${DEFAULT-VALUE}).")
    double spacingM;

    @Option(names = "--base-port", defaultValue = "5760", description = "TCP port of vehicle 0 (default ${DEFAULT-VALUE}).")
    int basePort;

    @Option(names = "--speedup", defaultValue = "1",
            description = "Simulation speed over wall time, > 0 and at most 100 (default ${DEFAULT-VALUE}).")
    double speedup;

    @Option(names = "--rate", defaultValue = "100", description = "Physics rate in Hz (default ${DEFAULT-VALUE}).")
    double rateHz;

    @Option(names = "--gps-delay", defaultValue = "2",
            description = "Seconds of simulated time before the vehicles are ready to arm: EKF using GPS, "
                    + "pre-arm checks passing, as SITL after ~42 s (default ${DEFAULT-VALUE}).")
    double gpsDelayS;

    @Option(names = "--seed", defaultValue = "1", description = "Root random seed (turbulence) (default ${DEFAULT-VALUE}).")
    long seed;

    @Override
    public Integer call() {
        FleetConfig cfg;
        ExperimentClock clock;
        try {
            Home h = Home.parse(home);
            List<Home> homes = FleetConfig.line(h, count, spacingM);
            cfg = new FleetConfig(count, "127.0.0.1", basePort, homes, rateHz, false, gpsDelayS, seed);
            clock = ExperimentClock.scaled(speedup);
        } catch (IllegalArgumentException e) {
            spec.commandLine().getErr().println("ardusim vehicles: " + e.getMessage());
            return Main.EXIT_USAGE;
        }
        Fleet fleet;
        try {
            fleet = Fleet.start(cfg, clock);
        } catch (IOException e) {
            spec.commandLine().getErr().println("ardusim vehicles: " + e.getMessage());
            return 1;
        }
        CountDownLatch done = new CountDownLatch(1);
        Thread hook = new Thread(() -> {
            fleet.close();
            done.countDown();
        }, "ardusim-vehicles-shutdown");
        Runtime.getRuntime().addShutdownHook(hook);
        List<Integer> ports = fleet.ports();
        System.out.printf("%d virtual ArduCopter(s) ready in %.0f ms, speed-up %s:%n", count, fleet.startupMs(), speedup);
        int shown = Math.min(ports.size(), 20);
        for (int i = 0; i < shown; i++) {
            System.out.printf("  vehicle %d: tcp:127.0.0.1:%d  (system id %d)%n", i, ports.get(i), Fleet.sysIdOf(i));
        }
        if (ports.size() > shown) {
            System.out.printf("  ... vehicle %d: tcp:127.0.0.1:%d%n", ports.size() - 1, ports.get(ports.size() - 1));
        }
        System.out.println("Ctrl-C to stop.");
        System.out.flush();
        try {
            done.await();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            fleet.close();
        }
        return 0;
    }
}
