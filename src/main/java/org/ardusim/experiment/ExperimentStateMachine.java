package org.ardusim.experiment;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.ardusim.experiment.collision.CollisionEvent;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Holds the current {@link ExperimentState}, makes only legal moves and tells the listeners. Thread-safe: moves
 * are serialised; listeners are called on the thread that made the move, after it, in registration order, each
 * guarded so that one that throws is logged and skipped. Also relays log lines, collisions and progress to the
 * listeners with the same guard, so the runner has one place to publish from.
 */
public final class ExperimentStateMachine {
    private static final Logger LOG = LoggerFactory.getLogger(ExperimentStateMachine.class);

    private final List<ExperimentListener> listeners = new CopyOnWriteArrayList<>();
    private final List<ExperimentState> history = new ArrayList<>();
    private ExperimentState state = ExperimentState.CONFIGURING;

    public ExperimentStateMachine() {
        history.add(state);
    }

    public void addListener(ExperimentListener listener) {
        listeners.add(java.util.Objects.requireNonNull(listener, "listener"));
    }

    public void removeListener(ExperimentListener listener) {
        listeners.remove(listener);
    }

    public synchronized ExperimentState state() {
        return state;
    }

    /** Every state entered so far, starting with CONFIGURING. */
    public synchronized List<ExperimentState> history() {
        return List.copyOf(history);
    }

    /**
     * Moves to {@code next}. An illegal move is a bug of the caller and throws {@link IllegalStateException}
     * ({@code illegal experiment state change TEST_FINISHED → TEST_IN_PROGRESS}).
     */
    public void moveTo(ExperimentState next) {
        ExperimentState from;
        synchronized (this) {
            if (!state.canMoveTo(next)) {
                throw new IllegalStateException("illegal experiment state change " + state + " → " + next);
            }
            from = state;
            state = next;
            history.add(next);
        }
        for (ExperimentListener l : listeners) {
            guarded(l, "stateChanged", () -> l.stateChanged(from, next));
        }
    }

    /**
     * Moves to SHUTTING_DOWN unless already there; returns whether this call made the move (so exactly one of
     * several racing stoppers — the protocol's end, the time limit, Ctrl-C — does the shutting down).
     */
    public boolean shutDown() {
        ExperimentState from;
        synchronized (this) {
            if (state == ExperimentState.SHUTTING_DOWN) {
                return false;
            }
            from = state;
            state = ExperimentState.SHUTTING_DOWN;
            history.add(state);
        }
        for (ExperimentListener l : listeners) {
            guarded(l, "stateChanged", () -> l.stateChanged(from, ExperimentState.SHUTTING_DOWN));
        }
        return true;
    }

    public void log(String line) {
        for (ExperimentListener l : listeners) {
            guarded(l, "logLine", () -> l.logLine(line));
        }
    }

    public void collision(CollisionEvent event) {
        for (ExperimentListener l : listeners) {
            guarded(l, "collision", () -> l.collision(event));
        }
    }

    public void progress(ExperimentProgress progress) {
        for (ExperimentListener l : listeners) {
            guarded(l, "progress", () -> l.progress(progress));
        }
    }

    public void readiness(ReadinessProgress progress) {
        for (ExperimentListener l : listeners) {
            guarded(l, "readiness", () -> l.readiness(progress));
        }
    }

    private static void guarded(ExperimentListener l, String what, Runnable call) {
        try {
            call.run();
        } catch (RuntimeException e) {
            LOG.warn("experiment listener {} threw from {}; ignored", l.getClass().getName(), what, e);
        }
    }
}
