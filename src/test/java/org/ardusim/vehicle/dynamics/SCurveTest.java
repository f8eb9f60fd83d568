package org.ardusim.vehicle.dynamics;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.data.Offset.offset;

import org.junit.jupiter.api.Test;

class SCurveTest {
    @Test
    void longLegCruisesAtTheSpeedLimitAndEndsAtRest() {
        SCurve c = new SCurve();
        c.plan(150, 10, 2.5, 1);
        assertThat(c.peakSpeed()).isEqualTo(10);
        double maxV = 0;
        double maxA = 0;
        double prevA = 0;
        double maxJ = 0;
        double dt = 0.01;
        for (double t = 0; t <= c.duration(); t += dt) {
            c.evaluate(t);
            maxV = Math.max(maxV, c.v());
            maxA = Math.max(maxA, Math.abs(c.a()));
            maxJ = Math.max(maxJ, Math.abs(c.a() - prevA) / dt);
            prevA = c.a();
        }
        assertThat(maxV).isCloseTo(10, offset(1e-6));
        assertThat(maxA).isLessThanOrEqualTo(2.5 + 1e-9);
        assertThat(maxJ).isLessThan(1.05);
        c.evaluate(c.duration());
        assertThat(c.s()).isEqualTo(150);
        assertThat(c.v()).isZero();
    }

    @Test
    void shortLegNeverReachesTheSpeedLimitButCoversItsLength() {
        SCurve c = new SCurve();
        c.plan(3, 10, 2.5, 1);
        assertThat(c.peakSpeed()).isLessThan(10);
        c.evaluate(c.duration() / 2);
        assertThat(c.s()).isCloseTo(1.5, offset(1e-6));
        assertThat(c.v()).isCloseTo(c.peakSpeed(), offset(1e-6));
        double prev = -1;
        for (double t = 0; t <= c.duration(); t += 0.01) {
            c.evaluate(t);
            assertThat(c.s()).isGreaterThanOrEqualTo(prev - 1e-12);
            prev = c.s();
        }
    }

    @Test
    void squareRootControllerStopsExactlyWithTheGivenDeceleration() {
        // beyond the linear zone: v^2 = 2 a (e - lim/(2 p^2))
        double v = Shaping.sqrtController(20, 1, 2);
        assertThat(v * v).isCloseTo(2 * 2 * (20 - 1), offset(1e-9));
        assertThat(Shaping.sqrtController(0.5, 1, 2)).isCloseTo(0.5, offset(1e-12));
        assertThat(Shaping.sqrtController(-20, 1, 2)).isCloseTo(-v, offset(1e-12));
    }
}
