package org.ardusim.cli;

import java.io.IOException;
import java.nio.file.Path;
import java.util.Optional;
import java.util.concurrent.Callable;
import org.ardusim.experiment.study.Study;
import org.ardusim.experiment.study.StudyPlan;
import org.ardusim.sitl.SitlBinary;
import org.ardusim.sitl.SitlException;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** The {@code study} role: the paper's scalability study from a plan file, each run in its own JVM. */
@Command(name = "study", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = "Run a scalability study (the paper's load test over UAV counts, the SITL backend's scale, a "
                + "soak) from a plan file and write CSV data, PNG plots and summary.md into the output folder.")
final class StudyCommand implements Callable<Integer> {
    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Option(names = "--plan", required = true, description = "The plan (JSON), e.g. scripts/study-plans/short.json.")
    Path plan;

    @Option(names = "--out", defaultValue = "study",
            description = "Folder for the study's files (default ${DEFAULT-VALUE}; docs/benchmarks for the "
                    + "published figures).")
    Path out;

    @Option(names = "--sitl", description = "ArduCopter SITL binary for the SITL part (default: ARDUSIM_SITL, "
            + "then sitl/arducopter; the part is skipped without one).")
    Path sitl;

    @Option(names = "--resume", description = "Keep the runs of an earlier study into the same --out that ran the "
            + "same command to its end; run only the others (a plan cut short, or grown by repetitions or counts).")
    boolean resume;

    @Override
    public Integer call() {
        StudyPlan p;
        try {
            p = StudyPlan.read(plan);
        } catch (IOException | IllegalArgumentException e) {
            spec.commandLine().getErr().println("ardusim study: " + (e instanceof IOException
                    ? "cannot read the plan " + plan + ": " + e.getMessage() : e.getMessage()));
            return Main.EXIT_USAGE;
        }
        Optional<Path> binary;
        try {   // the launcher's own lookup: --sitl, then ARDUSIM_SITL, then sitl/arducopter
            binary = Optional.of(SitlBinary.locate(sitl == null ? null : sitl.toString(), null, System.getenv(),
                    Path.of("")));
        } catch (SitlException e) {
            String env = System.getenv(SitlBinary.ENV);
            if (sitl != null || env != null && !env.isBlank()) {   // named but unusable: say so; else skip the part
                spec.commandLine().getErr().println("ardusim study: " + e.getMessage().lines().findFirst().orElse(""));
                return Main.EXIT_USAGE;
            }
            binary = Optional.empty();
        }
        try {
            int failed = new Study(p, out, binary, line -> System.err.println(line), resume).run();
            return failed == 0 ? 0 : 1;
        } catch (IOException e) {
            spec.commandLine().getErr().println("ardusim study: " + e.getMessage());
            return 1;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return 130;
        }
    }
}
