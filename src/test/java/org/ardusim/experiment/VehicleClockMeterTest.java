package org.ardusim.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

/** The run's {@code vehicle clocks} line: each vehicle's time_boot_ms over the wall time of the test. */
class VehicleClockMeterTest {

    @Test
    void aVehicleAtTwiceRealTimeReadsTwoWhateverItsBootTimeAndItsReboots() {
        VehicleClockMeter meter = new VehicleClockMeter(2);
        meter.sample(0, 1_000, 0);
        assertThat(meter.speedup(0)).as("before the test: not counted").isNaN();
        meter.start();
        long wall = 0;
        long boot = 37_000;   // the vehicle booted 37 s (its time) before the test
        for (int k = 0; k < 50; k++) {   // 10 s of wall time at 5 Hz of vehicle time
            meter.sample(0, boot, wall);
            boot += 200;
            wall += 100_000_000L;
            if (k == 30) {
                boot = 120;   // rebooted: its clock started again
            }
        }
        assertThat(meter.speedup(0)).isCloseTo(2.0, within(0.01));
        assertThat(meter.speedup(1)).as("never heard").isNaN();
        assertThat(meter.summary(2)).isEqualTo(
                "vehicle clocks (from time_boot_ms): 2.00× mean, 2.00× slowest (UAV 0), asked 2×");
    }

    @Test
    void aVehicleThatFellBehindIsTheSlowest() {
        VehicleClockMeter meter = new VehicleClockMeter(3);
        meter.start();
        for (int k = 0; k <= 20; k++) {
            meter.sample(0, 200L * k, 100_000_000L * k);   // 2×
            meter.sample(1, 140L * k, 100_000_000L * k);   // 1.4×: the machine could not keep up
        }
        meter.sample(2, 0, 0);
        meter.sample(2, 100, 500_000_000L);   // half a second of wall time: no figure
        assertThat(meter.speedup(2)).isNaN();
        assertThat(meter.slowest()).isCloseTo(1.4, within(1e-9));
        assertThat(meter.summary(2.0)).isEqualTo(
                "vehicle clocks (from time_boot_ms): 1.70× mean, 1.40× slowest (UAV 1), asked 2×");
    }
}
