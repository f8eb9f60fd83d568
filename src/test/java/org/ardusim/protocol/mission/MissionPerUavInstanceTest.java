package org.ardusim.protocol.mission;

import static org.assertj.core.api.Assertions.assertThat;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.locks.LockSupport;
import org.ardusim.mission.Mission;
import org.ardusim.mission.MissionItem;
import org.ardusim.mission.MissionOptions;
import org.ardusim.protocol.ExperimentInfo;
import org.ardusim.protocol.OneInstancePerUav;
import org.ardusim.protocol.ProtocolThreads;
import org.ardusim.protocol.UavContext;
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
        try (OneInstancePerUav uavs = OneInstancePerUav.start(homes, Home.DEFAULT.latDeg(), Home.DEFAULT.lonDeg(),
                SPEEDUP)) {
            List<MissionProtocol> protocols = new ArrayList<>();
            List<ProtocolThreads> threads = new ArrayList<>();
            for (int i = 0; i < n; i++) {
                Home h = homes.get(i);
                Mission m = new Mission("UAV " + i, MissionItem.home(h.latDeg(), h.lonDeg(), 0), List.of(
                        MissionItem.takeoff(10), MissionItem.waypoint(h.latDeg() + 20 / 111_000.0, h.lonDeg(), 10),
                        MissionItem.land(0, 0)));
                MissionProtocol p = new MissionProtocol();
                p.configure(null);
                p.initialize(info);
                ProtocolThreads t = new ProtocolThreads();
                p.start(new UavContext(MissionProtocol.NAME, i, n, uavs.controller(i), uavs.radio(i), uavs.clock(),
                        Optional.of(m), t));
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
                assertThat(uavs.controller(i).telemetry().armed()).isFalse();
                assertThat(threads.get(i).stopAll(Duration.ofSeconds(5))).isEmpty();
            }
        }
    }
}
