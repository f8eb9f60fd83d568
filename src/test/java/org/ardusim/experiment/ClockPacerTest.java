package org.ardusim.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.ardusim.time.ExperimentClock;
import org.junit.jupiter.api.Test;

/** The SITL pacer's rule: the vehicles' rate from their heartbeat times, and the rate it gives the clock. */
class ClockPacerTest {

    @Test
    void heartbeatsOneVehicleSecondApartGiveTheVehiclesRate() {
        long[] ring = new long[ClockPacer.WINDOW];
        int count = 0;
        for (int k = 0; k < 9; k++) {   // a vehicle at 1.7×: one heartbeat per 1/1.7 s of wall time
            ring[count % ring.length] = (long) (k * 1e9 / 1.7);
            count++;
        }
        long last = (long) (8 * 1e9 / 1.7);
        assertThat(ClockPacer.rateOf(ring, count, last + 100_000_000L)).isCloseTo(1.7, within(1e-6));
        assertThat(ClockPacer.rateOf(ring, count, last + 2_000_000_000L)).as("silent for 3 periods: unknown")
                .isNaN();
        assertThat(ClockPacer.rateOf(ring, 2, last)).as("two heartbeats are not enough").isNaN();
        assertThat(ClockPacer.median(new double[] {1.9, 1.5, 1.7})).isEqualTo(1.7);
    }

    @Test
    void theClockFollowsTheVehiclesButNeverAboveTheAskedSpeedupNorForNoise() {
        assertThat(ClockPacer.target(1.7, 2, 2)).as("slower vehicles lower it").isEqualTo(1.7);
        assertThat(ClockPacer.target(2.3, 2, 1.7)).as("raised back, capped at the asked 2×").isEqualTo(2);
        assertThat(ClockPacer.target(1.99, 2, 2)).as("within the dead band: unchanged").isNaN();
        assertThat(ClockPacer.target(0.001, 2, 2)).as("floored at 1 % of the asked").isEqualTo(0.02);
    }

    @Test
    void theRunLogNamesAPacedClockOnly() {
        ExperimentClock clock = ExperimentClock.scaled(4);
        assertThat(ClockPacer.summary(clock)).as("never lowered").isNull();
        clock.setRate(3.5);
        clock.setRate(4);
        assertThat(ClockPacer.summary(clock))
                .isEqualTo("experiment clock paced to the vehicles: lowest 3.50×, last 4.00×, asked 4×");
    }
}
