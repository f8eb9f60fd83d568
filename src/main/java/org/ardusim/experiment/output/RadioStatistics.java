package org.ardusim.experiment.output;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.SortedMap;
import java.util.TreeMap;

/**
 * The radio's counters, generic: whatever named counters the radio keeps ({@code sent}, {@code delivered},
 * {@code lostToChannel}, {@code waitedForCarrier}, {@code collided}, {@code droppedFullBuffer}, ...) per UAV, and
 * their sums. Counter order is the order first met.
 *
 * @param total   each counter summed over the UAVs
 * @param perUav  UAV id → counter → value
 */
public record RadioStatistics(Map<String, Long> total, SortedMap<Integer, Map<String, Long>> perUav) {

    /** No radio (or no frames). */
    public static final RadioStatistics NONE = new RadioStatistics(Map.of(), Collections.emptySortedMap());

    public RadioStatistics {
        total = Collections.unmodifiableMap(new LinkedHashMap<>(total));
        SortedMap<Integer, Map<String, Long>> copy = new TreeMap<>();
        perUav.forEach((uav, counters) -> copy.put(uav, Collections.unmodifiableMap(new LinkedHashMap<>(counters))));
        perUav = Collections.unmodifiableSortedMap(copy);
    }

    /** Statistics from per-UAV counters, the totals being their sums. */
    public static RadioStatistics ofPerUav(Map<Integer, Map<String, Long>> perUav) {
        Map<String, Long> total = new LinkedHashMap<>();
        new TreeMap<>(perUav).forEach((uav, counters) -> counters.forEach((k, v) -> total.merge(k, v, Long::sum)));
        return new RadioStatistics(total, new TreeMap<>(perUav));
    }
}
