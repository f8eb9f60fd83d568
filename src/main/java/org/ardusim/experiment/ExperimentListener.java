package org.ardusim.experiment;

import org.ardusim.experiment.collision.CollisionEvent;

/**
 * Observes an experiment (the GUI, the CLI status line, tests). Every method has an empty default, so a listener
 * overrides what it needs. Contract, as for metrics listeners: methods are fast (they run on the runner's
 * threads — hand work to your own thread, e.g. the Swing EDT, and return), never throw (a throwing listener is
 * logged and the others still hear the event) and never call back into the experiment from inside a callback.
 */
public interface ExperimentListener {

    /** The lifecycle moved from {@code from} to {@code to} (a legal move of {@link ExperimentState}). */
    default void stateChanged(ExperimentState from, ExperimentState to) {
    }

    /** One line of the experiment log (already formatted, no trailing new line). */
    default void logLine(String line) {
    }

    /** The collision detector found a collision. */
    default void collision(CollisionEvent event) {
    }

    /** While the UAVs start: how many are ready to arm, about once a second (and once when the wait ends). */
    default void readiness(ReadinessProgress progress) {
    }

    /** Periodic progress, about once a second. */
    default void progress(ExperimentProgress progress) {
    }
}
