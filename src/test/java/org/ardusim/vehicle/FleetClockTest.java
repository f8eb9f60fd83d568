package org.ardusim.vehicle;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.time.Duration;
import org.ardusim.time.ExperimentClock;
import org.ardusim.time.ManualClock;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * The physics loop runs on the experiment clock it is given: never ahead of it, at its speed-up, and the clock never
 * runs more than a couple of steps ahead of the vehicles.
 */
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
    void aStalledPhysicsLoopHoldsTheExperimentClock() throws Exception {
        ExperimentClock clock = ExperimentClock.scaled(10);
        try (Fleet fleet = Fleet.start(FleetConfig.of(1).withBasePort(0).withGpsLockDelayS(0), clock)) {
            clock.sleep(Duration.ofMillis(200));   // the loop is running
            long[] during = new long[3];
            fleet.withVehicles(() -> {   // the loop cannot step while this holds its lock: a stall of 0.3 s wall
                during[0] = clock.nanoTime();
                during[1] = clock.heldNanos();
                long end = System.nanoTime() + 300_000_000L;
                while (System.nanoTime() < end) {
                    java.util.concurrent.locks.LockSupport.parkNanos(end - System.nanoTime());
                }
                during[2] = clock.nanoTime();
            });
            long step = 10_000_000L;   // 100 Hz physics
            assertThat(during[2] - during[0]).as("3 s at ×10 unheld; held: at most the hold and one step")
                    .isLessThanOrEqualTo(Fleet.HOLD_NANOS + step);
            assertThat(clock.heldNanos() - during[1]).as("the time lost while held")
                    .isGreaterThanOrEqualTo(3_000_000_000L - Fleet.HOLD_NANOS - step);
        }
        long released = clock.nanoTime();
        clock.sleep(Duration.ofMillis(100));
        assertThat(clock.nanoTime()).as("released when the fleet closes")
                .isGreaterThanOrEqualTo(released + 100_000_000L);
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
