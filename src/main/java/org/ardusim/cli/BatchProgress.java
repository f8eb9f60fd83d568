package org.ardusim.cli;

import java.util.List;
import org.ardusim.experiment.ExperimentProgress;

/**
 * Where a sweep is: {@code run 17/64 · 3 running · 2 failed · eta 4 min}.
 *
 * @param run     runs started so far (done + running): with one job, the number (from 1) of the run in progress,
 *                or of the last one done when none is running
 * @param total   runs in the sweep (in the shard, with {@code --shard})
 * @param running runs in progress (at most {@code --jobs})
 * @param failed  runs done that FAILED (could not start, or failed during their test)
 * @param etaS    estimated wall-clock seconds until the sweep ends; NaN before a first run has ended, and when
 *                none is running
 */
record BatchProgress(int run, int total, int running, int failed, double etaS) {

    /**
     * The progress with {@code done} runs ended in {@code doneS} wall seconds together and the runs in progress
     * for {@code runningS} seconds each, {@code jobs} at a time. With the mean duration of the runs done, each run
     * in progress has the mean less what it has run left (never below zero), each run not started the mean; the
     * time left is that work shared by the jobs, and never less than what the longest-left run in progress needs.
     * With one job: what the current run has left plus the mean for every run after it. {@code failed} counts the
     * runs done that failed.
     */
    static BatchProgress of(int done, int total, List<Double> runningS, int failed, double doneS, int jobs) {
        double eta = Double.NaN;
        if (done > 0 && !runningS.isEmpty()) {
            double meanS = doneS / done;
            double longest = 0;
            double work = meanS * Math.max(0, total - done - runningS.size());
            for (double s : runningS) {
                double left = Math.max(0, meanS - s);
                longest = Math.max(longest, left);
                work += left;
            }
            eta = Math.max(longest, work / Math.max(1, jobs));
        }
        return new BatchProgress(done + runningS.size(), total, runningS.size(), failed, eta);
    }

    /** {@code run 17/64 · 3 running · 2 failed · eta 4 min} (the estimate once there is one). */
    String line() {
        return "run " + run + "/" + total + " · " + running + " running · " + failed + " failed"
                + (Double.isFinite(etaS) ? " · eta " + ExperimentProgress.duration(etaS) : "");
    }
}
