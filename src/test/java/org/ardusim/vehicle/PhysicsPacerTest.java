package org.ardusim.vehicle;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

/** When the physics loop lowers the experiment clock, and when it raises it back. */
class PhysicsPacerTest {
    private static final long S = 1_000_000_000L;

    @Test
    void aLoopBehindThatCannotHoldTheRateLowersItBelowWhatItAchieves() {
        // asked 10×, 0.25 s of wall time flat out advanced 1.5 s: capacity 6×
        double r = PhysicsPacer.target(10, 10, 3 * S / 2, S / 4, true);
        assertThat(r).isCloseTo(PhysicsPacer.HEADROOM * 6, within(1e-9));
    }

    @Test
    void aLoopBehindForAMomentWithCapacityToSpareKeepsTheRate() {
        // late after a stall, but it steps 20× faster than real time: it catches up by itself
        assertThat(PhysicsPacer.target(10, 10, 5 * S, S / 4, true)).isNaN();
    }

    @Test
    void aLoopOnTimeWithRoomRaisesALoweredRateUpToTheAskedOne() {
        // at 4×, sleeping most of the time: 1 s advanced for 0.05 s busy = 20× capacity
        assertThat(PhysicsPacer.target(4, 10, S, S / 20, false)).isEqualTo(10);
        // capacity 8×: raised to 90 % of it
        assertThat(PhysicsPacer.target(4, 10, S, S / 8, false)).isCloseTo(7.2, within(1e-9));
        // already at the asked rate: nothing to do
        assertThat(PhysicsPacer.target(10, 10, S, S / 20, false)).isNaN();
    }

    @Test
    void noiseAndEmptyWindowsChangeNothing() {
        assertThat(PhysicsPacer.target(9, 10, (long) (9.05 / 0.9 * S), S, false)).as("within the dead band")
                .isNaN();
        assertThat(PhysicsPacer.target(10, 10, 0, S, true)).isNaN();
        assertThat(PhysicsPacer.target(10, 10, S, 0, true)).isNaN();
        assertThat(PhysicsPacer.target(10, 10, 1, S, true)).as("floored at 1 % of the asked").isEqualTo(0.1);
    }
}
