package org.ardusim.protocol.mission;

import static org.assertj.core.api.Assertions.assertThat;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.locks.LockSupport;
import org.ardusim.copter.Controller;
import org.ardusim.copter.ControllerConfig;
import org.ardusim.link.NioLoop;
import org.ardusim.link.TcpClientLink;
import org.ardusim.mission.Mission;
import org.ardusim.mission.MissionItem;
import org.ardusim.mission.MissionOptions;
import org.ardusim.protocol.Clock;
import org.ardusim.protocol.ExperimentInfo;
import org.ardusim.protocol.ProtocolThreads;
import org.ardusim.protocol.UavContext;
import org.ardusim.radio.RadioConfig;
import org.ardusim.radio.RadioFactory;
import org.ardusim.radio.SimulatedMedium;
import org.ardusim.radio.SystemRadioClock;
import org.ardusim.vehicle.Fleet;
import org.ardusim.vehicle.FleetConfig;
import org.ardusim.vehicle.Home;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * The mission protocol as on real UAVs: one instance per UAV, each knowing only its own mission (through its
 * context; {@code ExperimentInfo.missions()} empty) and ending when its own UAV has.
 */
class MissionPerUavInstanceTest {
    private static final double SPEEDUP = 10;

    @Test
    @Timeout(120)
    void eachInstanceFliesItsOwnContextsMissionAndFinishesWithItsOwnUav() throws Exception {
        int n = 2;
        List<Home> homes = FleetConfig.line(Home.DEFAULT, n, 10);
        ExperimentInfo info = new ExperimentInfo(n, Home.DEFAULT.latDeg(), Home.DEFAULT.lonDeg(), List.of(),
                MissionOptions.defaults(), 1, SPEEDUP);
        Clock clock = Clock.system(SPEEDUP);
        try (Fleet fleet = Fleet.start(FleetConfig.of(n).withBasePort(0).withSpeedup(SPEEDUP).withGpsLockDelayS(0)
                .withHomes(homes));
             NioLoop loop = new NioLoop("test-mission-link");
             SimulatedMedium medium = RadioFactory.simulated(RadioConfig.defaults(), n, (u, out) -> { },
                     new SystemRadioClock(SPEEDUP))) {
            List<MissionProtocol> protocols = new ArrayList<>();
            List<ProtocolThreads> threads = new ArrayList<>();
            List<Controller> controllers = new ArrayList<>();
            for (int i = 0; i < n; i++) {
                Controller c = new Controller(TcpClientLink.localhost(loop, fleet.port(i)),
                        ControllerConfig.defaults(i).withOrigin(Home.DEFAULT.latDeg(), Home.DEFAULT.lonDeg()))
                        .start();
                controllers.add(c);
                assertThat(c.awaitReady(Duration.ofSeconds(20))).isTrue();
                // as the runner does before any protocol starts: the vehicle has a position (GUIDED needs it)
                long locked = System.nanoTime() + Duration.ofSeconds(20).toNanos();
                while (fleet.snapshot(i).timeS() < 0.2) {
                    assertThat(System.nanoTime()).as("UAV %d's GPS lock", i).isLessThan(locked);
                    LockSupport.parkNanos(5_000_000);
                }
                Home h = homes.get(i);
                Mission m = new Mission("UAV " + i, MissionItem.home(h.latDeg(), h.lonDeg(), 0), List.of(
                        MissionItem.takeoff(10), MissionItem.waypoint(h.latDeg() + 20 / 111_000.0, h.lonDeg(), 10),
                        MissionItem.land(0, 0)));
                MissionProtocol p = new MissionProtocol();
                p.configure(null);
                p.initialize(info);
                ProtocolThreads t = new ProtocolThreads();
                p.start(new UavContext(MissionProtocol.NAME, i, n, c, medium.radio(i), clock, Optional.of(m), t));
                protocols.add(p);
                threads.add(t);
            }
            for (int i = 0; i < n; i++) {
                MissionProtocol p = protocols.get(i);
                long deadline = System.nanoTime() + Duration.ofSeconds(90).toNanos();
                while (!p.isFinished()) {
                    assertThat(System.nanoTime()).as("instance %d finished: %s", i, p.resultsText())
                            .isLessThan(deadline);
                    LockSupport.parkNanos(10_000_000);
                }
                assertThat(p.failure()).as(p.resultsText()).isEmpty();
                assertThat(p.phase(i)).isEqualTo(MissionProtocol.UavPhase.ENDED);
                assertThat(p.resultsText()).isEqualTo("1 of 1 UAVs completed their missions");
                assertThat(controllers.get(i).telemetry().armed()).isFalse();
                assertThat(threads.get(i).stopAll(Duration.ofSeconds(5))).isEmpty();
            }
            for (Controller c : controllers) {
                c.close();
            }
        }
    }
}
