package org.ardusim.protocol.mbcap;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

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
import org.ardusim.vehicle.Fleet;
import org.ardusim.vehicle.Home;
import org.ardusim.vehicle.VehicleSnapshot;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * MBCAP as on real UAVs: one instance per UAV, each knowing only its own mission and the other UAV only from its
 * beacons. Two crossing missions: they avoid each other, each instance ends with its own UAV, and the separation
 * each instance reports (its UAV to the other's beacon positions) agrees with the vehicles' true closest approach.
 */
class MbcapPerUavInstanceTest {
    private static final double SPEEDUP = 10;
    private static final double LAT = 39.482;
    private static final double LON = -0.346;
    private static final double M_LAT = 1 / 111_000.0;
    private static final double M_LON = M_LAT / Math.cos(Math.toRadians(LAT));

    private static Mission crossing(String name, double e0, double n0, double e1, double n1) {
        return new Mission(name, MissionItem.home(LAT + n0 * M_LAT, LON + e0 * M_LON, 0), List.of(
                MissionItem.takeoff(10), MissionItem.waypoint(LAT + n1 * M_LAT, LON + e1 * M_LON, 10),
                MissionItem.land(0, 0)));
    }

    @Test
    @Timeout(150)
    void twoInstancesAvoidEachOtherFromBeaconsAlone() throws Exception {
        List<Mission> missions = List.of(crossing("east", -70, 0, 70, 0), crossing("north", 0, -70, 0, 70));
        int n = missions.size();
        List<Home> homes = missions.stream().map(m -> new Home(m.home().latDeg(), m.home().lonDeg(), 0, 0)).toList();
        ExperimentInfo info = new ExperimentInfo(n, LAT, LON, List.of(), MissionOptions.defaults(), 1, SPEEDUP);
        try (OneInstancePerUav uavs = OneInstancePerUav.start(homes, LAT, LON, SPEEDUP)) {
            Fleet fleet = uavs.fleet();
            List<MbcapProtocol> protocols = new ArrayList<>();
            List<ProtocolThreads> threads = new ArrayList<>();
            for (int i = 0; i < n; i++) {
                MbcapProtocol p = new MbcapProtocol();
                p.configure(null);
                p.initialize(info);
                ProtocolThreads t = new ProtocolThreads();
                p.start(new UavContext(MbcapProtocol.NAME, i, n, uavs.controller(i), uavs.radio(i), uavs.clock(),
                        Optional.of(missions.get(i)), t));
                protocols.add(p);
                threads.add(t);
            }
            double closest = Double.POSITIVE_INFINITY;   // the vehicles' true closest approach, both in the air
            long deadline = System.nanoTime() + Duration.ofSeconds(120).toNanos();
            while (!protocols.stream().allMatch(MbcapProtocol::isFinished)) {
                assertThat(System.nanoTime()).as("both instances finished: %s / %s", protocols.get(0).resultsText(),
                        protocols.get(1).resultsText()).isLessThan(deadline);
                VehicleSnapshot a = fleet.snapshot(0);
                VehicleSnapshot b = fleet.snapshot(1);
                if (a.altRelM() > 5 && b.altRelM() > 5) {
                    closest = Math.min(closest, Math.hypot((a.latDeg() - b.latDeg()) / M_LAT,
                            (a.lonDeg() - b.lonDeg()) / M_LON));
                }
                LockSupport.parkNanos(5_000_000);
            }
            assertThat(closest).as("they crossed without colliding").isGreaterThan(5);
            assertThat(protocols.stream().mapToInt(MbcapProtocol::conflictsDetected).sum())
                    .as("the conflict was seen from the beacons").isPositive();
            System.out.printf(java.util.Locale.ROOT, "closest approach %.1f m; from beacons: %.1f m, %.1f m%n",
                    closest, protocols.get(0).minBeaconSeparationM(), protocols.get(1).minBeaconSeparationM());
            for (int i = 0; i < n; i++) {
                MbcapProtocol p = protocols.get(i);
                assertThat(p.failure()).as(p.resultsText()).isEmpty();
                assertThat(p.resultsText()).contains("1 of 1 UAVs ended their missions")
                        .contains("(to the others' beacon positions)");
                assertThat(p.minBeaconSeparationM()).as("instance %d: %s", i, p.resultsText())
                        .isCloseTo(closest, within(10.0));
                assertThat(threads.get(i).stopAll(Duration.ofSeconds(5))).isEmpty();
            }
        }
    }
}
