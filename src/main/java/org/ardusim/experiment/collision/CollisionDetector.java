package org.ardusim.experiment.collision;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * The UAV collision detector: pure logic, called by the runner every {@code collision.periodS} with a snapshot of
 * every UAV's position. Two UAVs collide when their horizontal distance is below {@code distanceM} and their
 * altitude difference below {@code altitudeDifferenceM} (both strict); UAVs landing or on the ground are skipped.
 * With {@code oncePerContact} a pair is reported when it comes into contact and not again until it has been seen
 * apart at a check; without, at every check it is in contact.
 *
 * <p>Cost per check is linear in the number of UAVs for spread-out fleets: positions are hashed into a horizontal
 * grid of {@code distanceM} cells and only the 3×3 neighbouring cells are compared. Not thread-safe: one owner
 * (the runner's collision task) calls {@link #check(List)}.
 */
public final class CollisionDetector {
    private final double distanceM;
    private final double altitudeDifferenceM;
    private final boolean oncePerContact;
    private Set<Long> inContact = new HashSet<>();
    private long collisionsReported;
    private long lastComparisons;

    public CollisionDetector(double distanceM, double altitudeDifferenceM, boolean oncePerContact) {
        if (!(distanceM > 0) || !Double.isFinite(distanceM)) {
            throw new IllegalArgumentException("collision distance must be > 0 m, got " + distanceM);
        }
        if (!(altitudeDifferenceM > 0) || !Double.isFinite(altitudeDifferenceM)) {
            throw new IllegalArgumentException("collision altitude difference must be > 0 m, got "
                    + altitudeDifferenceM);
        }
        this.distanceM = distanceM;
        this.altitudeDifferenceM = altitudeDifferenceM;
        this.oncePerContact = oncePerContact;
    }

    /**
     * Checks one snapshot (one position per UAV; a UAV id given twice is a bug and throws) and returns the new
     * collisions, ordered by (uavA, uavB).
     */
    public List<CollisionEvent> check(List<UavPosition> snapshot) {
        int n = snapshot.size();
        UavPosition[] flying = new UavPosition[n];
        int m = 0;
        Set<Integer> ids = new HashSet<>(n * 2);
        for (UavPosition p : snapshot) {
            if (!ids.add(p.uav())) {
                throw new IllegalArgumentException("UAV " + p.uav() + " appears twice in one snapshot");
            }
            if (!p.landingOrOnGround()) {
                flying[m++] = p;
            }
        }
        Map<Long, List<UavPosition>> grid = new HashMap<>(m * 2);
        for (int i = 0; i < m; i++) {
            grid.computeIfAbsent(cell(cellIndex(flying[i].xM()), cellIndex(flying[i].yM())), k -> new ArrayList<>(2))
                    .add(flying[i]);
        }
        List<CollisionEvent> events = new ArrayList<>();
        Set<Long> nowInContact = new HashSet<>();
        long comparisons = 0;
        for (int i = 0; i < m; i++) {
            UavPosition a = flying[i];
            long cx = cellIndex(a.xM());
            long cy = cellIndex(a.yM());
            for (long dx = -1; dx <= 1; dx++) {
                for (long dy = -1; dy <= 1; dy++) {
                    List<UavPosition> others = grid.get(cell(cx + dx, cy + dy));
                    if (others == null) {
                        continue;
                    }
                    for (UavPosition b : others) {
                        if (b.uav() <= a.uav()) {
                            continue; // each pair once, from its lower id
                        }
                        comparisons++;
                        double h = Math.hypot(a.xM() - b.xM(), a.yM() - b.yM());
                        double dz = Math.abs(a.zM() - b.zM());
                        if (h < distanceM && dz < altitudeDifferenceM) {
                            long pair = pair(a.uav(), b.uav());
                            nowInContact.add(pair);
                            if (!oncePerContact || !inContact.contains(pair)) {
                                events.add(new CollisionEvent(Math.max(a.timeS(), b.timeS()), a.uav(), b.uav(),
                                        (a.xM() + b.xM()) / 2, (a.yM() + b.yM()) / 2, (a.zM() + b.zM()) / 2, h, dz));
                            }
                        }
                    }
                }
            }
        }
        inContact = nowInContact;
        lastComparisons = comparisons;
        collisionsReported += events.size();
        events.sort((e1, e2) -> e1.uavA() != e2.uavA() ? Integer.compare(e1.uavA(), e2.uavA())
                : Integer.compare(e1.uavB(), e2.uavB()));
        return events;
    }

    /** Every collision reported so far. */
    public long collisionsReported() {
        return collisionsReported;
    }

    /** The pairs found in contact at the last check, each as {@code [lower id, higher id]}, sorted. */
    public List<int[]> pairsInContact() {
        long[] pairs = inContact.stream().mapToLong(Long::longValue).sorted().toArray();
        return Arrays.stream(pairs).mapToObj(p -> new int[] {(int) (p >>> 32), (int) p}).toList();
    }

    /** How many pairs the last check compared (for tests: the grid must keep this far below n²/2). */
    long lastComparisons() {
        return lastComparisons;
    }

    /** Forgets every contact: the next check reports every pair in contact as new. */
    public void reset() {
        inContact = new HashSet<>();
    }

    private long cellIndex(double v) {
        return (long) Math.floor(v / distanceM);
    }

    private static long cell(long cx, long cy) {
        // exact for the 3×3 neighbourhood: two cells share a key only when their indices differ by 2^32
        return ((long) (int) cx << 32) | ((int) cy & 0xFFFFFFFFL);
    }

    private static long pair(int a, int b) {
        return ((long) a << 32) | (b & 0xFFFFFFFFL);
    }
}
