package org.ardusim.experiment.output;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class FlightStatisticsTest {

    static PathSample s(double t, double x, double y, double z, double speed) {
        return new PathSample(t, 39.482, -0.346, z, x, y, z, speed, 0, "GUIDED");
    }

    @Test
    void aClimbAFlightAndALandingGiveTimeDistanceAndMaxSpeed() {
        List<PathSample> path = List.of(
                s(0, 0, 0, 0, 0),      // on the ground
                s(1, 0, 0, 0, 0),      // still on the ground: this second is not flight
                s(2, 0, 0, 10, 1),     // climbed 10 m
                s(3, 3, 4, 10, 5),     // 5 m horizontally
                s(4, 3, 4, 0, 7.5),    // descended 10 m
                s(5, 3, 4, 0, 0));     // landed
        FlightStatistics f = FlightStatistics.of(path);
        assertThat(f.samples()).isEqualTo(6);
        assertThat(f.durationS()).isEqualTo(5);
        assertThat(f.flightTimeS()).isEqualTo(3);
        assertThat(f.distanceM()).isEqualTo(25);
        assertThat(f.horizontalDistanceM()).isEqualTo(5);
        assertThat(f.maxSpeedMps()).isEqualTo(7.5);
        assertThat(f.maxHeightM()).isEqualTo(10);
    }

    @Test
    void groundIsTheFirstSamplesAltitudeNotZero() {
        List<PathSample> path = List.of(s(0, 0, 0, 30, 0), s(1, 0, 0, 30.4, 0), s(2, 0, 0, 30.2, 0));
        assertThat(FlightStatistics.of(path).flightTimeS()).as("within 0.5 m of the start").isZero();
    }

    @Test
    void aUavThatTookOffBeforeTheTestAndLandedCountsItsWholeFlight() {
        // a protocol's setup step (follow-me) takes off before the test and its path begin
        List<PathSample> path = List.of(s(0, 0, 0, 10, 0), s(10, 50, 0, 10, 5), s(20, 50, 0, 0, 0));
        assertThat(FlightStatistics.of(path).flightTimeS()).isEqualTo(20);
        assertThat(FlightStatistics.of(path).maxHeightM()).isEqualTo(10);
        assertThat(FlightStatistics.of(path, 0).flightTimeS()).as("the home's z as the ground").isEqualTo(20);
        assertThat(FlightStatistics.of(path.subList(0, 2), 0).flightTimeS()).as("still flying at the end")
                .isEqualTo(10);
    }

    @Test
    void anUnknownSpeedIsDerivedFromPositions() {
        List<PathSample> path = List.of(s(0, 0, 0, 10, Double.NaN), s(2, 8, 6, 10, Double.NaN));
        assertThat(FlightStatistics.of(path).maxSpeedMps()).isEqualTo(5);
    }

    @Test
    void aStraightLineAtConstantSpeedAddsUp() {
        List<PathSample> path = new ArrayList<>();
        for (int i = 0; i <= 400; i++) {
            path.add(s(i * 0.25, i * 2.5, 0, 20, 10));
        }
        FlightStatistics f = FlightStatistics.of(path);
        assertThat(f.distanceM()).isCloseTo(1000, within(1e-9));
        assertThat(f.flightTimeS()).isZero(); // never above its first sample
        assertThat(f.durationS()).isEqualTo(100);
    }

    @Test
    void anEmptyPathHasNoFigures() {
        assertThat(FlightStatistics.of(List.of())).isEqualTo(FlightStatistics.EMPTY);
    }

    @Test
    void samplesOutOfOrderAreABug() {
        assertThatThrownBy(() -> FlightStatistics.of(List.of(s(2, 0, 0, 0, 0), s(1, 0, 0, 0, 0))))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("out of time order");
    }
}
