package org.ardusim.experiment.output;

/** How a run ended: the {@code outcome} of summary.json and the first line of report.txt. */
public enum Outcome {
    /** The protocol's end condition was met. */
    COMPLETED,
    /** The configured time limit ({@code simulation.timeLimitS}) ended the test. */
    TIME_LIMIT,
    /** Stopped before its end (Ctrl-C, the Stop button): the figures cover the run up to that moment. */
    INTERRUPTED,
    /** An error ended the run (a vehicle lost, a protocol failure): the figures cover the run up to it. */
    FAILED;

    /** Whether the run ended as planned (COMPLETED or TIME_LIMIT), so its figures are whole. */
    public boolean ranToItsEnd() {
        return this == COMPLETED || this == TIME_LIMIT;
    }
}
