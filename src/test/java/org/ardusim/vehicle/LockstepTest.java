package org.ardusim.vehicle;

import static org.assertj.core.api.Assertions.assertThat;

import org.ardusim.mavlink.CopterMode;
import org.junit.jupiter.api.Test;

/** Lockstep fleets move only when stepped, and are deterministic for a seed (turbulence included). */
class LockstepTest {
    private static double[] fly(long seed) throws Exception {
        FleetConfig c = FleetConfig.of(2).withBasePort(0).withLockstep(true).withSeed(seed).withGpsLockDelayS(1);
        try (Fleet f = Fleet.start(c)) {
            f.stepSeconds(1.5);
            Vehicle v = f.vehicle(1);
            v.params[Vehicle.P_SIM_WIND_SPD] = 4;
            v.params[Vehicle.P_SIM_WIND_TURB] = 2;
            assertThat(v.setMode(CopterMode.GUIDED)).isNull();
            assertThat(v.arm(false)).isNull();
            assertThat(v.modes().current().doUserTakeoff(10, true)).isTrue();
            f.stepSeconds(10);
            assertThat(v.modes().current().setDestination(50, 20, 12)).isTrue();
            f.stepSeconds(20);
            VehicleSnapshot s = f.snapshot(1);
            assertThat(f.snapshot(0).armed()).isFalse();
            return new double[] {s.xM(), s.yM(), s.zM(), s.vxMps()};
        }
    }

    @Test
    void sameSeedSameFlightDifferentSeedDifferentTurbulence() throws Exception {
        double[] a = fly(42);
        double[] b = fly(42);
        double[] c = fly(43);
        assertThat(a).containsExactly(b);
        assertThat(a).isNotEqualTo(c);
        assertThat(Math.hypot(a[0] - 50, a[1] - 20)).as("reached the target despite the wind").isLessThan(2);
        assertThat(a[2]).isBetween(11.0, 13.0);
    }
}
