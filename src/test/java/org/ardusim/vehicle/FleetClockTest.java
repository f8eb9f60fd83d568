package org.ardusim.vehicle;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.time.Duration;
import org.ardusim.time.ExperimentClock;
import org.ardusim.time.ManualClock;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/** The physics loop runs on the experiment clock it is given: never ahead of it, and at its speed-up. */
@Timeout(60)
class FleetClockTest {

    @Test
    void theVehiclesTimeFollowsTheExperimentClockAndNeverRunsAheadOfIt() throws Exception {
        ExperimentClock clock = ExperimentClock.scaled(10);
        double startS = clock.nowS();   // before the loop reads its start
        try (Fleet fleet = Fleet.start(FleetConfig.of(2).withBasePort(0).withGpsLockDelayS(0), clock)) {
            long wall0 = System.nanoTime();
            clock.sleep(Duration.ofSeconds(2));
            double vehicleS = fleet.snapshot(1).timeS();
            double elapsedS = clock.nowS() - startS;
            assertThat(vehicleS).as("at most the clock's time since the fleet started, plus one step")
                    .isLessThanOrEqualTo(elapsedS + 0.01 + 1e-9);
            assertThat(System.nanoTime() - wall0).as("2 s at ×10 is at least 0.2 s of wall time")
                    .isGreaterThanOrEqualTo(200_000_000L);
            long end = System.nanoTime() + Duration.ofSeconds(30).toNanos();
            while (fleet.snapshot(1).timeS() < 1.0) {   // the vehicles get there, at whatever pace the machine allows
                assertThat(System.nanoTime()).as("1 s of vehicle time within 30 s of wall time").isLessThan(end);
                clock.sleep(Duration.ofMillis(100));
            }
        }
    }

    @Test
    void aClockThatDoesNotFlowNeedsALockstepFleet() throws Exception {
        assertThatThrownBy(() -> Fleet.start(FleetConfig.of(1).withBasePort(0), new ManualClock()))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("lockstep");
        try (Fleet lockstep = Fleet.start(FleetConfig.of(1).withBasePort(0).withLockstep(true), new ManualClock())) {
            lockstep.stepSeconds(0.5);
            assertThat(lockstep.snapshot(0).timeS()).isCloseTo(0.5, within(1e-9));
        }
    }
}
