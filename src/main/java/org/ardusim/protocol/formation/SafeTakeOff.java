package org.ardusim.protocol.formation;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;

/**
 * A safe take-off into a formation: UAVs on the ground are assigned to air slots minimising the total horizontal
 * distance ({@link Hungarian}; with the sum of Euclidean distances minimal, no two straight paths cross), then
 * grouped into waves. A wave is a set of UAVs that can fly at the same time: the straight ground-to-slot segments
 * of any two of them stay at least {@code separationM} apart. Waves go in order (the next starts when the
 * previous has reached its slots); within the plan the longest paths go first, so that the short hops of later
 * waves do not cross the air space of UAVs still climbing out.
 *
 * <p>All positions are local metres (east, north) in one frame.
 */
public final class SafeTakeOff {
    private SafeTakeOff() {
    }

    /** A point in local metres. */
    public record Point(double eastM, double northM) {
        public double distanceM(Point o) {
            return Math.hypot(eastM - o.eastM, northM - o.northM);
        }
    }

    /**
     * The plan.
     *
     * @param targetOfUav index into the targets for each UAV
     * @param waves       UAV indices per wave, in take-off order
     */
    public record Plan(int[] targetOfUav, List<List<Integer>> waves) {
        public Plan {
            targetOfUav = targetOfUav.clone();
            waves = waves.stream().map(List::copyOf).toList();
        }

        @Override
        public int[] targetOfUav() {
            return targetOfUav.clone();
        }

        /** The wave index of each UAV. */
        public int[] waveOfUav() {
            int[] w = new int[targetOfUav.length];
            for (int k = 0; k < waves.size(); k++) {
                for (int u : waves.get(k)) {
                    w[u] = k;
                }
            }
            return w;
        }
    }

    /** Plans the take-off of {@code ground.size()} UAVs to as many or more {@code targets}. */
    public static Plan plan(List<Point> ground, List<Point> targets, double separationM) {
        int[] none = new int[ground.size()];
        java.util.Arrays.fill(none, -1);
        return plan(ground, targets, separationM, none);
    }

    /**
     * As {@link #plan(List, List, double)}, with some UAVs pinned to a target: {@code pinned[uav]} is its target
     * index, or -1 to let the assignment choose (e.g. the master keeps slot 0).
     */
    public static Plan plan(List<Point> ground, List<Point> targets, double separationM, int[] pinned) {
        int n = ground.size();
        if (targets.size() < n) {
            throw new IllegalArgumentException(n + " UAVs but only " + targets.size() + " slots");
        }
        boolean[] pinnedTarget = new boolean[targets.size()];
        for (int p : pinned) {
            if (p >= 0) {
                pinnedTarget[p] = true;
            }
        }
        double span = 1;
        for (Point g : ground) {
            for (Point t : targets) {
                span = Math.max(span, g.distanceM(t));
            }
        }
        double forbidden = span * (n + 1) * 10;   // more than any assignment without it can cost
        double[][] cost = new double[n][targets.size()];
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < targets.size(); j++) {
                boolean allowed = pinned[i] >= 0 ? pinned[i] == j : !pinnedTarget[j];
                cost[i][j] = allowed ? ground.get(i).distanceM(targets.get(j)) : forbidden;
            }
        }
        int[] target = Hungarian.assign(cost);
        List<Integer> order = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            order.add(i);
        }
        order.sort(Comparator.comparingDouble((Integer i) -> -cost[i][target[i]]).thenComparingInt(i -> i));
        List<List<Integer>> waves = new ArrayList<>();
        for (int u : order) {
            Point a = ground.get(u);
            Point b = targets.get(target[u]);
            List<Integer> fit = null;
            // the first wave not earlier than any wave holding a conflicting UAV: keeps the ordering safe
            int earliest = 0;
            for (int k = 0; k < waves.size(); k++) {
                for (int o : waves.get(k)) {
                    if (segmentDistanceM(a, b, ground.get(o), targets.get(target[o])) < separationM) {
                        earliest = k + 1;
                        break;
                    }
                }
            }
            if (earliest < waves.size()) {
                fit = waves.get(earliest);
            } else {
                fit = new ArrayList<>();
                waves.add(fit);
            }
            fit.add(u);
        }
        for (List<Integer> w : waves) {
            w.sort(Comparator.naturalOrder());
        }
        return new Plan(target, waves);
    }

    /** The smallest distance between segments ab and cd (0 when they cross). */
    public static double segmentDistanceM(Point a, Point b, Point c, Point d) {
        if (crosses(a, b, c, d)) {
            return 0;
        }
        return Math.min(Math.min(pointSegmentM(a, c, d), pointSegmentM(b, c, d)),
                Math.min(pointSegmentM(c, a, b), pointSegmentM(d, a, b)));
    }

    private static double pointSegmentM(Point p, Point a, Point b) {
        double dx = b.eastM() - a.eastM();
        double dy = b.northM() - a.northM();
        double len2 = dx * dx + dy * dy;
        double t = len2 == 0 ? 0 : ((p.eastM() - a.eastM()) * dx + (p.northM() - a.northM()) * dy) / len2;
        t = Math.max(0, Math.min(1, t));
        return Math.hypot(p.eastM() - (a.eastM() + t * dx), p.northM() - (a.northM() + t * dy));
    }

    private static double cross(Point o, Point a, Point b) {
        return (a.eastM() - o.eastM()) * (b.northM() - o.northM()) - (a.northM() - o.northM()) * (b.eastM() - o.eastM());
    }

    private static boolean crosses(Point a, Point b, Point c, Point d) {
        double d1 = cross(c, d, a);
        double d2 = cross(c, d, b);
        double d3 = cross(a, b, c);
        double d4 = cross(a, b, d);
        return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
    }
}
