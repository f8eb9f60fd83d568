package org.ardusim.cli;

import org.ardusim.experiment.ExperimentProgress;

/**
 * Where a sweep is: {@code run 17/64 · 1 running · 2 failed · eta 4 min}.
 *
 * @param run     the number (from 1) of the run in progress, or of the last one done when none is running
 * @param total   runs in the sweep
 * @param running runs in progress (the sweep runs one at a time: 0 or 1)
 * @param failed  runs done that FAILED (could not start, or failed during their test)
 * @param etaS    estimated wall-clock seconds until the sweep ends; NaN before a first run has ended, and when
 *                none is running
 */
record BatchProgress(int run, int total, int running, int failed, double etaS) {

    /**
     * The progress with {@code done} runs ended in {@code doneS} wall seconds together and, when
     * {@code running}, the next one in progress for {@code currentS}: the time left is the mean duration of the
     * runs done for every run not done, less what the current one has run (never below zero for it).
     * {@code failed} counts the runs done that failed.
     */
    static BatchProgress of(int done, int total, boolean running, int failed, double doneS, double currentS) {
        double eta = Double.NaN;
        if (done > 0 && running) {
            double meanS = doneS / done;
            eta = Math.max(0, meanS - currentS) + meanS * Math.max(0, total - done - 1);
        }
        return new BatchProgress(running ? done + 1 : done, total, running ? 1 : 0, failed, eta);
    }

    /** {@code run 17/64 · 1 running · 2 failed · eta 4 min} (the estimate once there is one). */
    String line() {
        return "run " + run + "/" + total + " · " + running + " running · " + failed + " failed"
                + (Double.isFinite(etaS) ? " · eta " + ExperimentProgress.duration(etaS) : "");
    }
}
