package org.ardusim.protocol;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.locks.LockSupport;
import org.ardusim.copter.Controller;
import org.ardusim.copter.ControllerConfig;
import org.ardusim.link.NioLoop;
import org.ardusim.link.TcpClientLink;
import org.ardusim.radio.Radio;
import org.ardusim.radio.RadioConfig;
import org.ardusim.radio.RadioFactory;
import org.ardusim.radio.SimulatedMedium;
import org.ardusim.time.ExperimentClock;
import org.ardusim.vehicle.Fleet;
import org.ardusim.vehicle.FleetConfig;
import org.ardusim.vehicle.Home;

/**
 * What a protocol test needs to run one protocol instance per UAV, as on real multicopters: embedded vehicles at
 * the given homes, a ready and GPS-locked Controller on each (local metres from a common origin, as the real
 * runner sets at setup), a simulated medium for the radios, and one experiment clock for all of them, as the runner
 * hands down. Close stops all of it.
 */
public final class OneInstancePerUav implements AutoCloseable {
    private final Fleet fleet;
    private final NioLoop loop;
    private final SimulatedMedium medium;
    private final List<Controller> controllers = new ArrayList<>();
    private final Clock clock;

    private OneInstancePerUav(List<Home> homes, double originLat, double originLon, double speedup)
            throws IOException {
        int n = homes.size();
        ExperimentClock experiment = ExperimentClock.scaled(speedup);
        fleet = Fleet.start(FleetConfig.of(n).withBasePort(0).withGpsLockDelayS(0).withHomes(homes), experiment);
        loop = new NioLoop("test-instances-link", experiment);
        medium = RadioFactory.simulated(RadioConfig.defaults(), n, (u, out) -> { }, experiment);
        clock = Clock.of(experiment);
        for (int i = 0; i < n; i++) {
            Controller c = new Controller(TcpClientLink.localhost(loop, fleet.port(i)),
                    ControllerConfig.defaults(i).withOrigin(originLat, originLon)).start();
            controllers.add(c);
            assertThat(c.awaitReady(Duration.ofSeconds(20))).as("UAV %d ready", i).isTrue();
            // as the runner does before any protocol starts: the vehicle has a position (GUIDED needs it)
            long locked = System.nanoTime() + Duration.ofSeconds(20).toNanos();
            while (fleet.snapshot(i).timeS() < 0.2) {
                assertThat(System.nanoTime()).as("UAV %d's GPS lock", i).isLessThan(locked);
                LockSupport.parkNanos(5_000_000);
            }
        }
    }

    /** Starts the vehicles at {@code homes} and connects a Controller to each. */
    public static OneInstancePerUav start(List<Home> homes, double originLat, double originLon, double speedup)
            throws IOException {
        return new OneInstancePerUav(homes, originLat, originLon, speedup);
    }

    public Fleet fleet() {
        return fleet;
    }

    public Controller controller(int i) {
        return controllers.get(i);
    }

    public Radio radio(int i) {
        return medium.radio(i);
    }

    public Clock clock() {
        return clock;
    }

    @Override
    public void close() {
        for (Controller c : controllers) {
            c.close();
        }
        medium.close();
        loop.close();
        fleet.close();
    }
}
