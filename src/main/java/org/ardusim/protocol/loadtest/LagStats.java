package org.ardusim.protocol.loadtest;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * Lags of every UAV at every mark against the reference, and their statistics. Times are seconds from each UAV's
 * own start of the straight flight; {@code lag = time(uav, mark) − reference(mark)}; a mark the UAV or the
 * reference never passed (NaN) gives no lag.
 */
public final class LagStats {
    /** One lag. */
    public record Lag(int uav, double markM, double lagS) {
    }

    private final List<Lag> lags;
    private final double[] perUavMeanS;

    private LagStats(List<Lag> lags, double[] perUavMeanS) {
        this.lags = List.copyOf(lags);
        this.perUavMeanS = perUavMeanS;
    }

    /**
     * @param marksM      the mark distances
     * @param timesS      {@code timesS[uav][k]}: seconds from the UAV's start to mark k, NaN when not passed
     * @param referenceS  the reference's seconds to mark k, NaN when not passed
     */
    public static LagStats of(double[] marksM, double[][] timesS, double[] referenceS) {
        List<Lag> out = new ArrayList<>();
        double[] perUav = new double[timesS.length];
        for (int u = 0; u < timesS.length; u++) {
            double sum = 0;
            int n = 0;
            for (int k = 0; k < marksM.length; k++) {
                double t = timesS[u][k];
                double r = k < referenceS.length ? referenceS[k] : Double.NaN;
                if (!Double.isNaN(t) && !Double.isNaN(r)) {
                    out.add(new Lag(u, marksM[k], t - r));
                    sum += t - r;
                    n++;
                }
            }
            perUav[u] = n == 0 ? Double.NaN : sum / n;
        }
        return new LagStats(out, perUav);
    }

    public List<Lag> lags() {
        return lags;
    }

    public double meanS() {
        return lags.stream().mapToDouble(Lag::lagS).average().orElse(Double.NaN);
    }

    public double medianS() {
        double[] v = lags.stream().mapToDouble(Lag::lagS).sorted().toArray();
        if (v.length == 0) {
            return Double.NaN;
        }
        return v.length % 2 == 1 ? v[v.length / 2] : (v[v.length / 2 - 1] + v[v.length / 2]) / 2;
    }

    public double maxS() {
        return lags.stream().mapToDouble(Lag::lagS).max().orElse(Double.NaN);
    }

    public double minS() {
        return lags.stream().mapToDouble(Lag::lagS).min().orElse(Double.NaN);
    }

    /** The mean lag of each UAV (NaN for a UAV with no lag). */
    public double[] perUavMeanS() {
        return perUavMeanS.clone();
    }

    /** The statistics as report lines. */
    public String text() {
        StringBuilder b = new StringBuilder();
        b.append(String.format(Locale.ROOT, "lag over %d (UAV, mark) pairs: mean %.3f s, median %.3f s, max %.3f s,"
                + " min %.3f s", lags.size(), meanS(), medianS(), maxS(), minS()));
        double[] sorted = Arrays.stream(perUavMeanS).filter(d -> !Double.isNaN(d)).sorted().toArray();
        if (sorted.length > 0) {
            b.append(String.format(Locale.ROOT, "%nper-UAV mean lag: lowest %.3f s, highest %.3f s",
                    sorted[0], sorted[sorted.length - 1]));
        }
        b.append("\nper-UAV mean lag (s):");
        for (int u = 0; u < perUavMeanS.length; u++) {
            b.append(String.format(Locale.ROOT, "%s UAV %d %.3f", u == 0 ? "" : ",", u, perUavMeanS[u]));
        }
        return b.toString();
    }
}
