package org.ardusim.cli;

import java.io.PrintStream;
import org.ardusim.experiment.ExperimentException;
import org.ardusim.experiment.RunResult;
import org.ardusim.experiment.output.Outcome;
import org.slf4j.LoggerFactory;

/**
 * How the roles that run one experiment ({@code run}, {@code uav}) end it: the outcome in one line on standard
 * error, the results folder on standard output, and the exit code ({@link RunCommand}'s: 0 ran to its end, 1
 * failed or could not start, 130 interrupted).
 */
final class RunReport {
    /** One experiment, as a role runs it. */
    @FunctionalInterface
    interface Experiment {
        RunResult run() throws ExperimentException;
    }

    private RunReport() {
    }

    /**
     * Runs {@code experiment} and reports it under {@code role} (e.g. "ardusim run"); {@code beforeReport} runs
     * first whatever the ending (e.g. ending a progress line).
     */
    static int runAndReport(String role, PrintStream err, Experiment experiment, Runnable beforeReport) {
        try {
            RunResult r = experiment.run();
            beforeReport.run();
            err.println(role + ": " + r.outcome() + " — " + r.reason());
            r.folder().ifPresent(f -> System.out.println(f.toAbsolutePath()));
            System.out.flush();
            if (r.outcome() == Outcome.INTERRUPTED) {
                return RunCommand.EXIT_INTERRUPTED;
            }
            return r.outcome().ranToItsEnd() ? 0 : RunCommand.EXIT_FAILED;
        } catch (ExperimentException e) {
            beforeReport.run();
            err.println(role + ": " + RunCommand.singleLine(e.getMessage()));
            return RunCommand.EXIT_FAILED;
        } catch (RuntimeException e) {
            beforeReport.run();
            err.println(role + ": internal error: " + Main.oneLine(e) + " (" + e.getClass().getSimpleName() + ")");
            LoggerFactory.getLogger(RunReport.class).debug("internal error", e);
            return RunCommand.EXIT_FAILED;
        }
    }
}
