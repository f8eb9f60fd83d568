package org.ardusim.experiment;

import java.util.Collections;
import java.util.EnumMap;
import java.util.EnumSet;
import java.util.Map;
import java.util.Set;

/**
 * The lifecycle of one experiment, in order:
 *
 * <pre>
 * CONFIGURING → STARTING_UAVS → UAVS_CONFIGURED → SETUP_IN_PROGRESS → READY_FOR_TEST
 *                                     └──── (no setup step) ─────────────┘      ↓
 *                               TEST_FINISHED ← TEST_IN_PROGRESS ←──────────────┘
 * any state ──(end, stop, Ctrl-C, failure)──→ SHUTTING_DOWN (terminal)
 * </pre>
 *
 * A protocol without a setup step goes from UAVS_CONFIGURED straight to READY_FOR_TEST. Every state but
 * SHUTTING_DOWN may move to SHUTTING_DOWN, which is how an interrupted or failed run ends; TEST_FINISHED moves
 * only there. {@link #canMoveTo(ExperimentState)} is the one transition table.
 */
public enum ExperimentState {
    /** The configuration is being edited or read; nothing runs. */
    CONFIGURING,
    /** Vehicles (embedded or SITL) are being started and their controllers connected. */
    STARTING_UAVS,
    /** Every UAV is connected and configured (parameters, missions loaded). */
    UAVS_CONFIGURED,
    /** The protocol's optional blocking setup step runs. */
    SETUP_IN_PROGRESS,
    /** Waiting for Start. */
    READY_FOR_TEST,
    /** The protocol runs; the collision detector and the path recorder run. */
    TEST_IN_PROGRESS,
    /** The protocol said it is done or the time limit passed; results can be written. */
    TEST_FINISHED,
    /** Results are written, threads and vehicles stopped; the end. */
    SHUTTING_DOWN;

    private static final Map<ExperimentState, Set<ExperimentState>> NEXT = table();

    /** Whether a move from this state to {@code next} is legal. */
    public boolean canMoveTo(ExperimentState next) {
        return NEXT.get(this).contains(next);
    }

    /** The states this one may move to (empty for SHUTTING_DOWN). */
    public Set<ExperimentState> next() {
        return NEXT.get(this);
    }

    /** Whether this is the last state. */
    public boolean isTerminal() {
        return this == SHUTTING_DOWN;
    }

    private static Map<ExperimentState, Set<ExperimentState>> table() {
        Map<ExperimentState, Set<ExperimentState>> t = new EnumMap<>(ExperimentState.class);
        t.put(CONFIGURING, EnumSet.of(STARTING_UAVS, SHUTTING_DOWN));
        t.put(STARTING_UAVS, EnumSet.of(UAVS_CONFIGURED, SHUTTING_DOWN));
        t.put(UAVS_CONFIGURED, EnumSet.of(SETUP_IN_PROGRESS, READY_FOR_TEST, SHUTTING_DOWN));
        t.put(SETUP_IN_PROGRESS, EnumSet.of(READY_FOR_TEST, SHUTTING_DOWN));
        t.put(READY_FOR_TEST, EnumSet.of(TEST_IN_PROGRESS, SHUTTING_DOWN));
        t.put(TEST_IN_PROGRESS, EnumSet.of(TEST_FINISHED, SHUTTING_DOWN));
        t.put(TEST_FINISHED, EnumSet.of(SHUTTING_DOWN));
        t.put(SHUTTING_DOWN, EnumSet.noneOf(ExperimentState.class));
        t.replaceAll((k, v) -> Collections.unmodifiableSet(v));
        return Collections.unmodifiableMap(t);
    }
}
