package org.ardusim.protocol.formation;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

class HungarianTest {

    private static double bruteForce(double[][] cost, int row, boolean[] used) {
        if (row == cost.length) {
            return 0;
        }
        double best = Double.POSITIVE_INFINITY;
        for (int j = 0; j < cost[0].length; j++) {
            if (!used[j]) {
                used[j] = true;
                best = Math.min(best, cost[row][j] + bruteForce(cost, row + 1, used));
                used[j] = false;
            }
        }
        return best;
    }

    private static void assertPermutation(int[] a, int cols) {
        boolean[] seen = new boolean[cols];
        for (int c : a) {
            assertThat(seen[c]).as("column %d used twice", c).isFalse();
            seen[c] = true;
        }
    }

    @Test
    void matchesBruteForceOnSmallRandomMatrices() {
        SplittableRandom rnd = new SplittableRandom(7);
        for (int trial = 0; trial < 300; trial++) {
            int n = 1 + rnd.nextInt(7);
            int m = n + rnd.nextInt(3);
            double[][] c = new double[n][m];
            for (double[] row : c) {
                for (int j = 0; j < m; j++) {
                    row[j] = trial % 3 == 0 ? rnd.nextInt(4) : rnd.nextDouble(-50, 100);   // ties and negatives too
                }
            }
            int[] a = Hungarian.assign(c);
            assertPermutation(a, m);
            assertThat(Hungarian.totalCost(c, a)).isCloseTo(bruteForce(c, 0, new boolean[m]),
                    org.assertj.core.data.Offset.offset(1e-9));
        }
    }

    @Test
    void knownExample() {
        double[][] c = {{4, 1, 3}, {2, 0, 5}, {3, 2, 2}};
        int[] a = Hungarian.assign(c);
        assertThat(Hungarian.totalCost(c, a)).isEqualTo(5);
        assertThat(a).containsExactly(1, 0, 2);
    }

    @Test
    @Timeout(10)
    void twoHundredByTwoHundredIsFastAndNoWorseThanGreedy() {
        SplittableRandom rnd = new SplittableRandom(11);
        int n = 200;
        double[][] c = new double[n][n];
        for (double[] row : c) {
            for (int j = 0; j < n; j++) {
                row[j] = rnd.nextDouble(0, 1000);
            }
        }
        long t0 = System.nanoTime();
        int[] a = Hungarian.assign(c);
        long ms = (System.nanoTime() - t0) / 1_000_000;
        assertPermutation(a, n);
        assertThat(ms).as("200×200 in %d ms", ms).isLessThan(5_000);
        // the identity and a greedy assignment are never better
        double identity = 0;
        for (int i = 0; i < n; i++) {
            identity += c[i][i];
        }
        boolean[] used = new boolean[n];
        double greedy = 0;
        for (int i = 0; i < n; i++) {
            int best = -1;
            for (int j = 0; j < n; j++) {
                if (!used[j] && (best < 0 || c[i][j] < c[i][best])) {
                    best = j;
                }
            }
            used[best] = true;
            greedy += c[i][best];
        }
        double opt = Hungarian.totalCost(c, a);
        assertThat(opt).isLessThanOrEqualTo(greedy).isLessThanOrEqualTo(identity);
    }

    @Test
    void refusesMoreRowsThanColumnsAndNonFiniteCosts() {
        assertThatThrownBy(() -> Hungarian.assign(new double[][] {{1}, {2}})).hasMessageContaining("more rows");
        assertThatThrownBy(() -> Hungarian.assign(new double[][] {{Double.NaN}})).hasMessageContaining("finite");
        assertThat(Hungarian.assign(new double[0][0])).isEmpty();
    }
}
