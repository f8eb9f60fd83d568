package org.ardusim.experiment.output;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.math.BigDecimal;
import java.math.RoundingMode;
import java.util.Locale;
import java.util.Random;
import org.junit.jupiter.api.Test;

class DecimalTest {
    @Test
    void writesWhatPercentFWritesAwayFromTies() {
        Random r = new Random(11);
        int compared = 0;
        for (int i = 0; i < 50_000; i++) {
            int decimals = r.nextInt(8);
            double v = switch (i % 4) {
                case 0 -> r.nextGaussian() * 3000;           // local metres
                case 1 -> 39 + r.nextDouble();               // latitude
                case 2 -> r.nextDouble() * 1e-3 - 5e-4;      // near zero, both signs
                default -> (r.nextDouble() - 0.5) * 1e9;     // large
            };
            BigDecimal exact = new BigDecimal(v).movePointRight(decimals);
            BigDecimal frac = exact.subtract(new BigDecimal(exact.toBigInteger())).abs();
            if (frac.subtract(new BigDecimal("0.5")).abs().compareTo(new BigDecimal("1e-6")) < 0) {
                continue;   // a near-tie: either neighbour is a correct rounding
            }
            String expected = String.format(Locale.ROOT, "%." + decimals + "f", v);
            if (expected.matches("-0(\\.0*)?")) {
                expected = expected.substring(1);   // ours has no sign on a zero
            }
            assertThat(Decimal.format(v, decimals)).as("%s with %d decimals", v, decimals).isEqualTo(expected);
            compared++;
        }
        assertThat(compared).isGreaterThan(47_000);
    }

    @Test
    void edgeCases() {
        assertThat(Decimal.format(0, 3)).isEqualTo("0.000");
        assertThat(Decimal.format(-0.0, 3)).isEqualTo("0.000");
        assertThat(Decimal.format(-0.0004, 3)).isEqualTo("0.000");
        assertThat(Decimal.format(-0.0006, 3)).isEqualTo("-0.001");
        assertThat(Decimal.format(0.25, 1)).isEqualTo("0.3");    // 0.25 is exact: half away from zero
        assertThat(Decimal.format(-2.5, 0)).isEqualTo("-3");
        assertThat(Decimal.format(9.9996, 3)).isEqualTo("10.000");
        assertThat(Decimal.format(39.4820001, 7)).isEqualTo("39.4820001");
        assertThat(Decimal.format(1.05e-7, 7)).isEqualTo("0.0000001");
        assertThat(Decimal.format(Double.NaN, 3)).isEqualTo("NaN");
        assertThat(Decimal.format(Double.NEGATIVE_INFINITY, 3)).isEqualTo("-Infinity");
        assertThat(Decimal.format(3e20, 2)).isEqualTo(String.format(Locale.ROOT, "%.2f", 3e20));
        assertThat(new BigDecimal(Decimal.format(123456789.123456, 6)))
                .isEqualByComparingTo(new BigDecimal(123456789.123456).setScale(6, RoundingMode.HALF_UP));
        assertThatThrownBy(() -> Decimal.format(1, 10)).isInstanceOf(IllegalArgumentException.class);
    }
}
