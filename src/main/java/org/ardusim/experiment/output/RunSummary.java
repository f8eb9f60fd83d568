package org.ardusim.experiment.output;

import java.time.Instant;
import java.util.List;
import java.util.Objects;
import org.ardusim.experiment.collision.CollisionEvent;

/**
 * Everything summary.json and report.txt say about one run. The runner fills it at the end.
 *
 * @param protocol        the protocol's name
 * @param outcome         how the run ended
 * @param outcomeReason   one line saying why ({@code protocol finished}, {@code time limit of 300 s},
 *                        {@code interrupted by SIGINT}, the error message)
 * @param startedAt       wall-clock start of the run
 * @param endedAt         wall-clock end of the run
 * @param testDurationS   simulated seconds from the start of the test to its end (0 when it never started)
 * @param seed            the root random seed ({@code simulation.seed})
 * @param uavs            one entry per UAV, in id order
 * @param radio           the radio counters
 * @param collisions      every collision detected, in time order
 * @param protocolResult  the protocol's results text (may be empty, never null)
 */
public record RunSummary(String protocol, Outcome outcome, String outcomeReason, Instant startedAt,
        Instant endedAt, double testDurationS, long seed, List<UavResult> uavs, RadioStatistics radio,
        List<CollisionEvent> collisions, String protocolResult) {
    public RunSummary {
        Objects.requireNonNull(protocol, "protocol");
        Objects.requireNonNull(outcome, "outcome");
        Objects.requireNonNull(outcomeReason, "outcomeReason");
        Objects.requireNonNull(startedAt, "startedAt");
        Objects.requireNonNull(endedAt, "endedAt");
        Objects.requireNonNull(radio, "radio");
        Objects.requireNonNull(protocolResult, "protocolResult");
        uavs = List.copyOf(uavs);
        collisions = List.copyOf(collisions);
    }
}
