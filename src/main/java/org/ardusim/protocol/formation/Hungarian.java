package org.ardusim.protocol.formation;

import java.util.Arrays;

/**
 * Minimum-cost assignment (the Hungarian method with row/column potentials and shortest augmenting paths):
 * {@code rows ≤ columns}, every row gets a distinct column, the total cost is minimal. O(rows² · columns) time,
 * O(columns) extra memory besides the matrix; 200 × 200 takes milliseconds.
 */
public final class Hungarian {
    private Hungarian() {
    }

    /**
     * The column of each row in a minimum-cost assignment.
     *
     * @param cost {@code cost[row][column]}, finite, rectangular, rows ≤ columns
     */
    public static int[] assign(double[][] cost) {
        int n = cost.length;
        if (n == 0) {
            return new int[0];
        }
        int m = cost[0].length;
        if (n > m) {
            throw new IllegalArgumentException("more rows than columns: " + n + " > " + m);
        }
        for (double[] row : cost) {
            if (row.length != m) {
                throw new IllegalArgumentException("cost matrix is not rectangular");
            }
            for (double c : row) {
                if (!Double.isFinite(c)) {
                    throw new IllegalArgumentException("costs must be finite, got " + c);
                }
            }
        }
        // 1-based: column 0 is a virtual column holding the row being inserted
        double[] rowPot = new double[n + 1];
        double[] colPot = new double[m + 1];
        int[] rowOfCol = new int[m + 1];
        int[] prevCol = new int[m + 1];
        double[] slack = new double[m + 1];
        boolean[] visited = new boolean[m + 1];
        for (int row = 1; row <= n; row++) {
            rowOfCol[0] = row;
            int col = 0;
            Arrays.fill(slack, Double.POSITIVE_INFINITY);
            Arrays.fill(visited, false);
            do {
                visited[col] = true;
                int r = rowOfCol[col];
                double delta = Double.POSITIVE_INFINITY;
                int next = -1;
                for (int j = 1; j <= m; j++) {
                    if (visited[j]) {
                        continue;
                    }
                    double reduced = cost[r - 1][j - 1] - rowPot[r] - colPot[j];
                    if (reduced < slack[j]) {
                        slack[j] = reduced;
                        prevCol[j] = col;
                    }
                    if (slack[j] < delta) {
                        delta = slack[j];
                        next = j;
                    }
                }
                for (int j = 0; j <= m; j++) {
                    if (visited[j]) {
                        rowPot[rowOfCol[j]] += delta;
                        colPot[j] -= delta;
                    } else {
                        slack[j] -= delta;
                    }
                }
                col = next;
            } while (rowOfCol[col] != 0);
            // flip the augmenting path back to the virtual column
            do {
                int p = prevCol[col];
                rowOfCol[col] = rowOfCol[p];
                col = p;
            } while (col != 0);
        }
        int[] colOfRow = new int[n];
        for (int j = 1; j <= m; j++) {
            if (rowOfCol[j] != 0) {
                colOfRow[rowOfCol[j] - 1] = j - 1;
            }
        }
        return colOfRow;
    }

    /** The total cost of an assignment. */
    public static double totalCost(double[][] cost, int[] colOfRow) {
        double s = 0;
        for (int i = 0; i < colOfRow.length; i++) {
            s += cost[i][colOfRow[i]];
        }
        return s;
    }
}
