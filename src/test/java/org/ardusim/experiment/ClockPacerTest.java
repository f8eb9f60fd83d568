package org.ardusim.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.ardusim.time.ExperimentClock;
import org.junit.jupiter.api.Test;

/** The SITL pacer's rule: the vehicles' rate from their clocks (time_boot_ms) against the wall clock, and the rate it gives the clock. */
class ClockPacerTest {

    @Test
    void theVehiclesTimeOverTheWallTimeGivesItsRate() {
        long[] wall = new long[ClockPacer.WINDOW];
        long[] boot = new long[ClockPacer.WINDOW];
        int count = 0;
        long lastWall = 0;
        for (int k = 0; k < 60; k++) {   // a vehicle at 1.7×: GLOBAL_POSITION_INT every 200 vehicle ms
            long bootMs = 5_000 + 200L * k;
            lastWall = (long) (k * 0.2e9 / 1.7);
            count = ClockPacer.add(wall, boot, count, lastWall, bootMs);
        }
        assertThat(count).as("one sample kept per vehicle second of the 12 s").isEqualTo(12);
        assertThat(ClockPacer.rateOf(wall, boot, count, lastWall + 100_000_000L)).isCloseTo(1.7, within(1e-6));
        assertThat(ClockPacer.rateOf(wall, boot, count, lastWall + 2_000_000_000L)).as("silent for 3 spacings: unknown")
                .isNaN();
        assertThat(ClockPacer.median(new double[] {1.9, 1.5, 1.7})).isEqualTo(1.7);
    }

    @Test
    void aRebootStartsTheWindowAgain() {
        long[] wall = new long[ClockPacer.WINDOW];
        long[] boot = new long[ClockPacer.WINDOW];
        int count = 0;
        for (int k = 0; k < 10; k++) {
            count = ClockPacer.add(wall, boot, count, k * 1_000_000_000L, 40_000 + 1_000L * k);
        }
        count = ClockPacer.add(wall, boot, count, 10_000_000_000L, 300);   // rebooted: its clock starts again
        count = ClockPacer.add(wall, boot, count, 11_000_000_000L, 1_300);
        assertThat(count).isEqualTo(2);
        assertThat(ClockPacer.rateOf(wall, boot, count, 11_000_000_000L)).as("two samples are not enough").isNaN();
        count = ClockPacer.add(wall, boot, count, 12_000_000_000L, 2_300);
        assertThat(ClockPacer.rateOf(wall, boot, count, 12_000_000_000L)).isCloseTo(1.0, within(1e-9));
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
