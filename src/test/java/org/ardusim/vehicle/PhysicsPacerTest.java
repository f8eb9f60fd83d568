package org.ardusim.vehicle;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

/** When the physics loop lowers the experiment clock's rate, and when it raises it back. */
class PhysicsPacerTest {
    private static final long S = 1_000_000_000L;

    @Test
    void aLoopThatHeldTheClockSetsItsRateToWhatTheLoopAchieved() {
        // asked 10×, half a wall second advanced 3 s (6×) and the clock was held 2 s: the rate becomes 6×
        assertThat(PhysicsPacer.target(10, 10, 3 * S, S / 2, S / 2, 2 * S)).isCloseTo(6, within(1e-9));
    }

    @Test
    void holdsOfALoopThatMostlySleptAreWakeUpLatencyAndKeepTheRate() {
        // held 0.5 s of 5, but the loop was busy only 30 % of the window: a lower rate would not help
        assertThat(PhysicsPacer.target(10, 10, 9 * S / 2, S / 2, 3 * S / 20, S / 2)).isNaN();
    }

    @Test
    void aLoopThatDidNotHoldTheClockRaisesALoweredRateStepByStepUpToTheAskedOne() {
        // at 4×, sleeping most of the time (capacity 40×): raised by at most 25 % per decision
        assertThat(PhysicsPacer.target(4, 10, 2 * S, S / 2, S / 20, 0)).isCloseTo(5, within(1e-9));
        // at 9×: up to the asked 10×, not beyond
        assertThat(PhysicsPacer.target(9, 10, 9 * S / 2, S / 2, S / 20, 0)).isEqualTo(10);
        // capacity 5.5×: raised to 90 % of it only
        assertThat(PhysicsPacer.target(4, 10, 2 * S, S / 2, 4 * S / 11, 0)).isCloseTo(4.95, within(1e-6));
        // already at the asked rate: nothing to do
        assertThat(PhysicsPacer.target(10, 10, 5 * S, S / 2, S / 20, 0)).isNaN();
    }

    @Test
    void noiseAndEmptyWindowsChangeNothing() {
        assertThat(PhysicsPacer.target(10, 10, 5 * S, S / 2, S / 2, S / 20)).as("held less than 2 %").isNaN();
        assertThat(PhysicsPacer.target(4, 10, 2 * S, S / 2, (long) (2 * S / (4.05 / 0.9)), 0))
                .as("a raise within the dead band").isNaN();
        assertThat(PhysicsPacer.target(10, 10, 0, S / 2, S / 2, S)).isNaN();
        assertThat(PhysicsPacer.target(10, 10, S, 0, 0, S)).isNaN();
        assertThat(PhysicsPacer.target(0.15, 10, 1, S, S, S)).as("floored at 1 % of the asked").isEqualTo(0.1);
    }

    @Test
    void oneStalledStepHalvesTheRateAtMostInsteadOfDroppingItToTheFloor() {
        // one 10 ms step that took 2.5 s of wall time (a collector pause, a stalled machine): achieved 0.004×
        assertThat(PhysicsPacer.target(1, 1, S / 100, 5 * S / 2, 5 * S / 2, S / 10)).isEqualTo(0.5);
        // and the next window, the loop back to its pace, raises it again
        assertThat(PhysicsPacer.target(0.5, 1, S / 4, S / 2, S / 10, 0)).isCloseTo(0.625, within(1e-9));
    }
}
