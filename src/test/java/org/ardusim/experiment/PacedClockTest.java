package org.ardusim.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.concurrent.atomic.AtomicLong;
import org.junit.jupiter.api.Test;

/** The experiment clock follows a rate that changes, continuously; the pacer's rate rule from heartbeat times. */
class PacedClockTest {
    private final AtomicLong wall = new AtomicLong(1_000_000_000L);

    @Test
    void aRateChangeContinuesFromTheCurrentTime() {
        PacedClock c = new PacedClock(2, wall::get);
        wall.addAndGet(1_000_000_000L);
        assertThat(c.nanoTime()).isEqualTo(2_000_000_000L);
        c.setRate(1.5);
        assertThat(c.nanoTime()).as("no jump at the change").isEqualTo(2_000_000_000L);
        wall.addAndGet(2_000_000_000L);
        assertThat(c.nanoTime()).isEqualTo(5_000_000_000L);
        assertThat(c.wallNanos(3_000_000_000L)).as("wall time of 3 experiment seconds at 1.5×")
                .isEqualTo(2_000_000_000L);
    }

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
}
