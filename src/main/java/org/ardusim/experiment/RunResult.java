package org.ardusim.experiment;

import java.nio.file.Path;
import java.util.Optional;
import org.ardusim.experiment.output.Outcome;
import org.ardusim.experiment.output.RunSummary;

/**
 * How a run ended.
 *
 * @param outcome the outcome written into summary.json
 * @param reason  one line saying why
 * @param folder  the results folder (empty when the run was stopped before its test started)
 * @param summary what summary.json says (empty with the folder)
 */
public record RunResult(Outcome outcome, String reason, Optional<Path> folder, Optional<RunSummary> summary) {
}
