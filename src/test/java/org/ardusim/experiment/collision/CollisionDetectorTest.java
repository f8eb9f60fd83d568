package org.ardusim.experiment.collision;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

class CollisionDetectorTest {

    private static UavPosition at(int uav, double x, double y, double z) {
        return new UavPosition(uav, 10, x, y, z, false);
    }

    @Test
    void twoUavsCloseHorizontallyAndInAltitudeCollide() {
        CollisionDetector d = new CollisionDetector(5, 20, true);
        List<CollisionEvent> events = d.check(List.of(at(3, 0, 0, 10), at(1, 3, 4 - 1e-9, 25)));
        assertThat(events).hasSize(1);
        CollisionEvent e = events.get(0);
        assertThat(e.uavA()).isEqualTo(1);
        assertThat(e.uavB()).isEqualTo(3);
        assertThat(e.horizontalDistanceM()).isCloseTo(5, org.assertj.core.data.Offset.offset(1e-6));
        assertThat(e.altitudeDifferenceM()).isEqualTo(15);
        assertThat(e.xM()).isEqualTo(1.5);
        assertThat(e.zM()).isEqualTo(17.5);
        assertThat(e.timeS()).isEqualTo(10);
        assertThat(e.describe()).startsWith("collision between UAV 1 and UAV 3 at t=10.0 s");
    }

    @Test
    void theThresholdsAreStrict() {
        CollisionDetector d = new CollisionDetector(5, 20, false);
        assertThat(d.check(List.of(at(0, 0, 0, 0), at(1, 5, 0, 0)))).as("exactly 5 m apart").isEmpty();
        assertThat(d.check(List.of(at(0, 0, 0, 0), at(1, 1, 0, 20)))).as("exactly 20 m above").isEmpty();
        assertThat(d.check(List.of(at(0, 0, 0, 0), at(1, 1, 0, 19.9)))).hasSize(1);
    }

    @Test
    void uavsLandingOrOnTheGroundAreSkipped() {
        CollisionDetector d = new CollisionDetector(5, 20, false);
        List<UavPosition> s = List.of(at(0, 0, 0, 10), new UavPosition(1, 10, 0, 0, 10, true));
        assertThat(d.check(s)).isEmpty();
    }

    @Test
    void aPairIsReportedOncePerContactEpisode() {
        CollisionDetector d = new CollisionDetector(5, 20, true);
        List<UavPosition> close = List.of(at(0, 0, 0, 10), at(1, 1, 0, 10));
        List<UavPosition> apart = List.of(at(0, 0, 0, 10), at(1, 100, 0, 10));
        assertThat(d.check(close)).hasSize(1);
        assertThat(d.check(close)).as("still in contact").isEmpty();
        assertThat(d.pairsInContact()).hasSize(1);
        assertThat(d.check(apart)).isEmpty();
        assertThat(d.pairsInContact()).isEmpty();
        assertThat(d.check(close)).as("a new episode").hasSize(1);
        assertThat(d.collisionsReported()).isEqualTo(2);
    }

    @Test
    void withoutOncePerContactEveryCheckReports() {
        CollisionDetector d = new CollisionDetector(5, 20, false);
        List<UavPosition> close = List.of(at(0, 0, 0, 10), at(1, 1, 0, 10));
        assertThat(d.check(close)).hasSize(1);
        assertThat(d.check(close)).hasSize(1);
        assertThat(d.collisionsReported()).isEqualTo(2);
    }

    @Test
    void uavsInNeighbouringCellsAcrossNegativeCoordinatesAreFound() {
        CollisionDetector d = new CollisionDetector(5, 20, false);
        assertThat(d.check(List.of(at(0, -0.5, -0.5, 0), at(1, 0.5, 0.5, 0)))).hasSize(1);
        assertThat(d.check(List.of(at(0, -4.9, 0, 0), at(1, 0, 0, 0)))).hasSize(1);
    }

    @Test
    void aUavGivenTwiceIsABug() {
        CollisionDetector d = new CollisionDetector(5, 20, false);
        assertThatThrownBy(() -> d.check(List.of(at(0, 0, 0, 0), at(0, 1, 1, 1))))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("UAV 0 appears twice");
    }

    @Test
    void badThresholdsAreRefused() {
        assertThatThrownBy(() -> new CollisionDetector(0, 20, true)).hasMessageContaining("distance must be > 0");
        assertThatThrownBy(() -> new CollisionDetector(5, -1, true)).hasMessageContaining("altitude difference");
    }

    @Test
    void thousandUavsGiveExactlyTheBruteForcePairs() {
        Random random = new Random(42);
        CollisionDetector d = new CollisionDetector(5, 20, false);
        for (int round = 0; round < 5; round++) {
            List<UavPosition> s = new ArrayList<>();
            for (int i = 0; i < 1000; i++) {
                // a dense 300 m square: hundreds of pairs within 5 m
                s.add(new UavPosition(i, round, random.nextDouble() * 300 - 150, random.nextDouble() * 300 - 150,
                        random.nextDouble() * 60, random.nextInt(20) == 0));
            }
            List<String> expected = new ArrayList<>();
            for (UavPosition a : s) {
                for (UavPosition b : s) {
                    if (a.uav() < b.uav() && !a.landingOrOnGround() && !b.landingOrOnGround()
                            && Math.hypot(a.xM() - b.xM(), a.yM() - b.yM()) < 5 && Math.abs(a.zM() - b.zM()) < 20) {
                        expected.add(a.uav() + "-" + b.uav());
                    }
                }
            }
            List<String> found = d.check(s).stream().map(e -> e.uavA() + "-" + e.uavB()).toList();
            assertThat(expected).hasSizeGreaterThan(50);
            assertThat(found).containsExactlyElementsOf(expected);
        }
    }

    @Test
    void thousandSpreadOutUavsAreComparedWithTheirNeighboursOnly() {
        Random random = new Random(7);
        List<UavPosition> s = new ArrayList<>();
        for (int i = 0; i < 1000; i++) {
            s.add(new UavPosition(i, 0, random.nextDouble() * 5000, random.nextDouble() * 5000, 20, false));
        }
        CollisionDetector d = new CollisionDetector(5, 20, true);
        d.check(s);
        // brute force compares 499 500 pairs a check; 1000 UAVs over 25 km² have a handful of grid neighbours
        assertThat(d.lastComparisons()).isLessThan(1000);
    }

    @Test
    void uavsStackedInOneSpotAreAllPairedOnce() {
        List<UavPosition> s = new ArrayList<>();
        for (int i = 0; i < 300; i++) {
            s.add(new UavPosition(i, 0, i * 1e-3, 0, 10, false));
        }
        CollisionDetector d = new CollisionDetector(5, 20, true);
        assertThat(d.check(s)).hasSize(300 * 299 / 2);
    }
}
