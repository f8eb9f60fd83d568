package org.ardusim.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicReference;
import org.ardusim.experiment.ExperimentException;
import org.ardusim.experiment.ExperimentRunner;
import org.ardusim.experiment.RunResult;
import org.ardusim.experiment.Sweep;
import org.ardusim.experiment.config.ConfigException;
import org.ardusim.experiment.config.ExperimentConfig;
import org.ardusim.experiment.output.Outcome;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * The {@code batch} role: every run of a sweep file in turn ({@link Sweep}), one results folder each, and
 * {@code index.csv} in the output folder with one row per run, rewritten after each run. A run that fails is
 * recorded and the sweep goes on; Ctrl-C interrupts the current run (its results are still written) and ends
 * the sweep. Exit 0 when every run ran to its end, 1 when one failed, 2 for a bad batch file, 130 interrupted.
 */
@Command(name = "batch", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = "Run a sweep of experiments from a batch file, one results folder each plus index.csv.",
        footer = {"", "Batch file (JSON):",
            "  {\"base\": \"base.json\", \"vary\": {\"radio.model\": [\"UNRESTRICTED\", \"FIXED_RANGE\"]}, "
                    + "\"repetitions\": 3}"})
final class BatchCommand implements Callable<Integer> {
    static final String INDEX = "index.csv";

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Parameters(paramLabel = "FILE", description = "The batch file.")
    Path file;

    @Option(names = "--output", paramLabel = "DIR",
            description = "Folder for every run's results folder and index.csv (output.folder of each run).")
    String output;

    @Option(names = "--base-port", paramLabel = "PORT", defaultValue = "5760",
            description = "TCP port of vehicle 0; 0 = any free ports (default ${DEFAULT-VALUE}).")
    int basePort;

    @Override
    public Integer call() {
        PrintStream err = System.err;
        ConsoleLog.warningsOnly();
        Sweep sweep;
        try {
            sweep = Sweep.load(file);
            if (output != null) {
                List<Sweep.Run> runs = new ArrayList<>();
                for (Sweep.Run r : sweep.runs()) {
                    runs.add(new Sweep.Run(r.index(), r.values(), r.repetition(),
                            r.config().with("output.folder", output)));
                }
                sweep = new Sweep(runs, sweep.parameters());
            }
        } catch (ConfigException e) {
            err.println("ardusim batch: " + RunCommand.singleLine(String.join("; ", e.problems())));
            return Main.EXIT_USAGE;
        }
        Path outDir = Path.of(output != null ? output : sweep.runs().get(0).config().output().folder());
        AtomicBoolean interrupted = new AtomicBoolean();
        AtomicReference<ExperimentRunner> current = new AtomicReference<>();
        CtrlC ctrlC = CtrlC.onSignal("batch", () -> {
            interrupted.set(true);
            ExperimentRunner r = current.get();
            if (r != null) {
                r.stop("interrupted by a signal (Ctrl-C)");
            }
        });
        List<String> rows = new ArrayList<>();
        rows.add(header(sweep));
        boolean anyFailed = false;
        try {
            for (Sweep.Run run : sweep.runs()) {
                if (interrupted.get()) {
                    break;
                }
                err.printf(Locale.ROOT, "run %d/%d %s repetition %d%n", run.index() + 1, sweep.runs().size(),
                        run.values(), run.repetition());
                ExperimentRunner runner = new ExperimentRunner(run.config()).basePort(basePort);
                current.set(runner);
                if (interrupted.get()) {
                    runner.stop("interrupted by a signal (Ctrl-C)");
                }
                RunResult r;
                try {
                    r = runner.run();
                } catch (ExperimentException e) {
                    r = new RunResult(Outcome.FAILED, RunCommand.singleLine(e.getMessage()), java.util.Optional.empty(),
                            java.util.Optional.empty());
                } catch (RuntimeException e) {
                    r = new RunResult(Outcome.FAILED, "internal error: " + Main.oneLine(e),
                            java.util.Optional.empty(), java.util.Optional.empty());
                }
                err.println("  " + r.outcome() + " — " + r.reason());
                anyFailed |= !r.outcome().ranToItsEnd() && r.outcome() != Outcome.INTERRUPTED;
                rows.add(row(sweep, run, r));
                writeIndex(outDir, rows);
            }
            System.out.println(outDir.resolve(INDEX).toAbsolutePath());
            System.out.flush();
        } catch (IOException e) {
            err.println("ardusim batch: cannot write " + outDir.resolve(INDEX) + ": " + e.getMessage());
            return 1;
        } finally {
            ctrlC.close();
        }
        if (interrupted.get()) {
            return RunCommand.EXIT_INTERRUPTED;
        }
        return anyFailed ? 1 : 0;
    }

    private static String header(Sweep sweep) {
        List<String> h = new ArrayList<>(List.of("run", "repetition"));
        h.addAll(sweep.parameters());
        h.addAll(List.of("seed", "outcome", "outcome_reason", "folder", "test_duration_s", "uavs", "collisions",
                "radio_sent", "radio_delivered"));
        return String.join(",", h.stream().map(BatchCommand::csv).toList());
    }

    private static String row(Sweep sweep, Sweep.Run run, RunResult r) {
        List<String> c = new ArrayList<>();
        c.add(String.valueOf(run.index()));
        c.add(String.valueOf(run.repetition()));
        for (String p : sweep.parameters()) {
            c.add(run.values().get(p));
        }
        ExperimentConfig cfg = run.config();
        c.add(String.valueOf(cfg.simulation().seed()));
        c.add(r.outcome().name());
        c.add(r.reason());
        c.add(r.folder().map(f -> f.getFileName().toString()).orElse(""));
        c.add(r.summary().map(s -> String.format(Locale.ROOT, "%.3f", s.testDurationS())).orElse(""));
        c.add(r.summary().map(s -> String.valueOf(s.uavs().size())).orElse(""));
        c.add(r.summary().map(s -> String.valueOf(s.collisions().size())).orElse(""));
        c.add(r.summary().map(s -> String.valueOf(s.radio().total().getOrDefault("sent", 0L))).orElse(""));
        c.add(r.summary().map(s -> String.valueOf(s.radio().total().getOrDefault("delivered", 0L))).orElse(""));
        return String.join(",", c.stream().map(BatchCommand::csv).toList());
    }

    static String csv(String s) {
        if (s == null) {
            return "";
        }
        return s.contains(",") || s.contains("\"") || s.contains("\n")
                ? "\"" + s.replace("\"", "\"\"").replace("\n", " ") + "\"" : s;
    }

    /** Rewrites index.csv whole (temporary file, then an atomic rename), so it is never half written. */
    private static void writeIndex(Path outDir, List<String> rows) throws IOException {
        Files.createDirectories(outDir);
        Path tmp = outDir.resolve(INDEX + ".tmp");
        Files.write(tmp, rows, StandardCharsets.UTF_8);
        Files.move(tmp, outDir.resolve(INDEX), StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
    }
}
