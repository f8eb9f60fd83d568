package org.ardusim.experiment;

import java.util.Map;
import java.util.Optional;
import java.util.concurrent.ConcurrentHashMap;
import java.util.function.Consumer;
import org.ardusim.copter.CopterListener;
import org.ardusim.experiment.output.UavLoss;
import org.ardusim.time.ExperimentClock;

/**
 * Which UAVs lost their link during a run, and when, heard from their Controllers ({@link CopterListener}: called
 * on the link loop, so it only records and returns). The first loss of each UAV is kept, with when its heartbeats
 * came back, if they did; times are on the experiment clock, reported from the start of the test.
 */
final class LinkLosses implements CopterListener {
    private record Loss(long atNanos, String reason, long regainedNanos) {
    }

    private final ExperimentClock clock;
    private final Consumer<String> log;
    private final Map<Integer, Loss> losses = new ConcurrentHashMap<>();
    private final Map<Integer, String> causes = new ConcurrentHashMap<>();

    /** @param log told one line per loss and per regain (fast: the runner's log) */
    LinkLosses(ExperimentClock clock, Consumer<String> log) {
        this.clock = clock;
        this.log = log;
    }

    @Override
    public void onLinkLost(int uavId, String reason) {
        String why = causes.getOrDefault(uavId, reason);
        if (losses.putIfAbsent(uavId, new Loss(clock.nanoTime(), why, 0)) == null) {
            log.accept("UAV " + uavId + ": link lost: " + why);
        }
    }

    @Override
    public void onLinkUp(int uavId) {
        losses.computeIfPresent(uavId, (k, l) -> l.regainedNanos != 0 ? l
                : new Loss(l.atNanos, l.reason, Math.max(1, clock.nanoTime())));
        if (losses.containsKey(uavId)) {
            log.accept("UAV " + uavId + ": link regained");
        }
    }

    /** Names why UAV {@code uavId}'s link went (its SITL process exited), for the loss recorded or to come. */
    void cause(int uavId, String why) {
        causes.put(uavId, why);
        losses.computeIfPresent(uavId, (k, l) -> new Loss(l.atNanos, why, l.regainedNanos));
    }

    /** Whether UAV {@code uavId} is lost now (lost, not regained). */
    boolean lostNow(int uavId) {
        Loss l = losses.get(uavId);
        return l != null && l.regainedNanos == 0;
    }

    /** Whether any UAV was lost. */
    boolean any() {
        return !losses.isEmpty();
    }

    /** UAV {@code uavId}'s loss, times from {@code testStartNanos} (the experiment clock). */
    Optional<UavLoss> of(int uavId, long testStartNanos) {
        Loss l = losses.get(uavId);
        if (l == null) {
            return Optional.empty();
        }
        return Optional.of(new UavLoss((l.atNanos - testStartNanos) / 1e9, l.reason,
                l.regainedNanos == 0 ? Double.NaN : (l.regainedNanos - testStartNanos) / 1e9));
    }
}
