package org.ardusim.experiment.output;

import java.util.Locale;

/**
 * Fixed-point decimal text for the results files that hold millions of numbers (paths, mobility traces): the value
 * rounded half away from zero to {@code decimals} places, a dot, no grouping, no exponent — what {@code %.Nf}
 * writes with {@link Locale#ROOT}, about ten times faster and without the formatter's garbage. Where the scaled
 * value is too large to round in a {@code long} it falls back to {@link String#format}; NaN and infinities are
 * written as {@code String.valueOf} writes them. A value that rounds to zero is written without a minus sign.
 */
public final class Decimal {
    private static final long[] POW10 = {1, 10, 100, 1_000, 10_000, 100_000, 1_000_000, 10_000_000, 100_000_000,
        1_000_000_000};
    // below 1e9 a scaled value's rounding error (half an ulp, < 1e-7) cannot move it across a tie it is more than
    // 1e-6 away from: only values that close to a tie may round to the other neighbour than %.Nf does
    private static final double LIMIT = 1e9;

    private Decimal() {
    }

    /** Appends {@code v} with {@code decimals} places (0..9) to {@code out}; returns {@code out}. */
    public static StringBuilder append(StringBuilder out, double v, int decimals) {
        if (decimals < 0 || decimals >= POW10.length) {
            throw new IllegalArgumentException("decimals must be 0.." + (POW10.length - 1) + ", got " + decimals);
        }
        if (Double.isNaN(v) || Double.isInfinite(v)) {
            return out.append(v);
        }
        double scaled = Math.abs(v) * POW10[decimals];
        if (!(scaled < LIMIT)) {
            return out.append(String.format(Locale.ROOT, "%." + decimals + "f", v));
        }
        long r = (long) Math.floor(scaled + 0.5);
        if (r != 0 && v < 0) {
            out.append('-');
        }
        long whole = r / POW10[decimals];
        out.append(whole);
        if (decimals > 0) {
            out.append('.');
            long frac = r % POW10[decimals];
            for (int d = decimals - 1; d > 0 && frac < POW10[d]; d--) {
                out.append('0');
            }
            out.append(frac);
        }
        return out;
    }

    /** {@code v} with {@code decimals} places as a string. */
    public static String format(double v, int decimals) {
        return append(new StringBuilder(24), v, decimals).toString();
    }
}
