package org.ardusim.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import org.ardusim.experiment.ExperimentChecks;
import org.ardusim.experiment.ExperimentListener;
import org.ardusim.experiment.ExperimentProgress;
import org.ardusim.experiment.ExperimentRunner;
import org.ardusim.experiment.ExperimentState;
import org.ardusim.experiment.ReadinessProgress;
import org.ardusim.experiment.collision.CollisionEvent;
import org.ardusim.experiment.config.ConfigException;
import org.ardusim.experiment.config.ExperimentConfig;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * The {@code run} role: one experiment headless. Flags override single configuration keys; a one-line status on
 * standard error while it runs; the results folder on standard output at the end. Exit codes: 0 the test ran to
 * its end (protocol finished or time limit), 1 it failed or could not start (one line saying why), 2 a usage or
 * configuration error, 130 interrupted (Ctrl-C) — results then still written, marked INTERRUPTED.
 */
@Command(name = "run", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = "Run one experiment headless and write its results folder.",
        footer = {"", "Examples:",
            "  ardusim run --missions missions/ten --speedup 10",
            "  ardusim run --config my.json --set radio.model=FIXED_RANGE --set radio.rangeM=300 --seed 7"})
final class RunCommand implements Callable<Integer> {
    static final int EXIT_FAILED = 1;
    static final int EXIT_INTERRUPTED = 130;

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Option(names = "--config", paramLabel = "FILE", description = "Configuration file (JSON, see docs/config.md).")
    Path configFile;

    @Option(names = "--uavs", paramLabel = "N", description = "Number of UAVs (uavs.count); default: one per mission.")
    String uavs;

    @Option(names = "--backend", paramLabel = "embedded|sitl", description = "Flight controllers (uavs.backend).")
    String backend;

    @Option(names = "--sitl", paramLabel = "PATH", description = "ArduPilot SITL arducopter binary (uavs.sitlBinary).")
    String sitl;

    @Option(names = "--protocol", paramLabel = "NAME", description = "Protocol to run (protocol.name).")
    String protocol;

    @Option(names = "--missions", paramLabel = "FILE|DIR",
            description = "Mission file, or folder of .waypoints (one per UAV, name order) or KML (missions.path).")
    String missions;

    @Option(names = "--output", paramLabel = "DIR", description = "Folder the results folder goes into (output.folder).")
    String output;

    @Option(names = "--speedup", paramLabel = "K", description = "Simulated seconds per wall second (simulation.speedup).")
    String speedup;

    @Option(names = "--seed", paramLabel = "S", description = "Root random seed (simulation.seed).")
    String seed;

    @Option(names = "--time-limit", paramLabel = "SECONDS",
            description = "End the test after this many simulated seconds (simulation.timeLimitS).")
    String timeLimit;

    @Option(names = "--set", paramLabel = "KEY=VALUE",
            description = "Set any configuration key, e.g. --set radio.model=FIXED_RANGE (repeatable).")
    List<String> sets = new ArrayList<>();

    @Option(names = "--base-port", paramLabel = "PORT", defaultValue = "5760",
            description = "TCP port of vehicle 0, vehicle i on PORT+10*i; 0 = any free ports (default ${DEFAULT-VALUE}).")
    int basePort;

    @Option(names = "--status-every", paramLabel = "SECONDS", defaultValue = "5",
            description = "When standard error is not a terminal, a status line every this many wall seconds "
                    + "(default ${DEFAULT-VALUE}; 0 = none).")
    double statusEveryS;

    @Option(names = "--verbose", description = "Show the INFO log on standard error too (run.log always has it).")
    boolean verbose;

    @Override
    public Integer call() {
        PrintStream err = System.err;
        if (!verbose) {
            ConsoleLog.warningsOnly();
        }
        ExperimentConfig config;
        try {
            config = configFile == null ? ExperimentConfig.defaults() : ExperimentConfig.load(configFile);
            config = config.withAll(overrides());
        } catch (ConfigException e) {
            err.println("ardusim run: " + String.join("; ", e.problems()));
            return Main.EXIT_USAGE;
        } catch (IllegalArgumentException e) {
            err.println("ardusim run: " + e.getMessage());
            return Main.EXIT_USAGE;
        }
        List<String> problems = ExperimentChecks.problems(config);
        if (!problems.isEmpty()) {
            err.println("ardusim run: " + singleLine(String.join("; ", problems)));
            return Main.EXIT_USAGE;
        }
        ExperimentRunner runner = new ExperimentRunner(config).basePort(basePort);
        StatusLine status = new StatusLine(err, System.console() != null, statusEveryS);
        runner.machine().addListener(status);
        CtrlC ctrlC = CtrlC.onSignal("run", () -> runner.stop("interrupted by a signal (Ctrl-C)"));
        try {
            return RunReport.runAndReport("ardusim run", err, runner::run, status::end);
        } finally {
            err.flush();
            ctrlC.close();
        }
    }

    /** Several lines (e.g. where the SITL binary was looked for) joined into one. */
    static String singleLine(String message) {
        return message == null ? "" : message.strip().replaceAll("([:;.])\\s*\\R\\s*", "$1 ")
                .replaceAll("\\s*\\R\\s*", "; ");
    }

    Map<String, String> overrides() {
        Map<String, String> m = new LinkedHashMap<>();
        put(m, "uavs.count", uavs);
        put(m, "uavs.backend", backend);
        put(m, "uavs.sitlBinary", sitl);
        put(m, "protocol.name", protocol);
        put(m, "missions.path", missions);
        put(m, "output.folder", output);
        put(m, "simulation.speedup", speedup);
        put(m, "simulation.seed", seed);
        put(m, "simulation.timeLimitS", timeLimit);
        for (String s : sets) {
            int eq = s.indexOf('=');
            if (eq <= 0) {
                throw new IllegalArgumentException("--set needs KEY=VALUE, got '" + s + "'");
            }
            m.put(s.substring(0, eq).trim(), s.substring(eq + 1).trim());
        }
        return m;
    }

    private static void put(Map<String, String> m, String key, String value) {
        if (value != null) {
            m.put(key, value);
        }
    }

    /** The one-line status: redrawn with \r on a terminal, else a line every few seconds and at each state. */
    static final class StatusLine implements ExperimentListener {
        private final PrintStream out;
        private final boolean tty;
        private final long everyNanos;
        private long lastPrint;
        private long collisions;
        private int width;

        StatusLine(PrintStream out, boolean tty, double everyS) {
            this.out = out;
            this.tty = tty;
            this.everyNanos = everyS <= 0 ? Long.MAX_VALUE : (long) (everyS * 1e9);
        }

        @Override
        public synchronized void stateChanged(ExperimentState from, ExperimentState to) {
            if (to == ExperimentState.TEST_IN_PROGRESS || to == ExperimentState.SHUTTING_DOWN) {
                show(to.name(), true);
            } else {
                show(to.name(), !tty);
            }
        }

        @Override
        public synchronized void collision(CollisionEvent event) {
            collisions++;
            show("COLLISION " + event.describe(), true);
        }

        @Override
        public synchronized void readiness(ReadinessProgress p) {
            long now = System.nanoTime();
            boolean done = p.ready() == p.total();
            if (tty) {
                show(p.statusLine(), done);
            } else if (done || lastPrint == 0 || now - lastPrint >= everyNanos) {
                show(p.statusLine(), true);
            }
        }

        @Override
        public synchronized void progress(ExperimentProgress p) {
            long now = System.nanoTime();
            if (tty) {
                show(p.statusLine(), false);
            } else if (lastPrint == 0 || now - lastPrint >= everyNanos) {
                show(p.statusLine(), true);
            }
        }

        private void show(String line, boolean keep) {
            if (tty) {
                String pad = line.length() < width ? " ".repeat(width - line.length()) : "";
                out.print("\r" + line + pad + (keep ? "\n" : ""));
                width = keep ? 0 : line.length();
            } else if (keep) {
                out.println(line);
                lastPrint = System.nanoTime();
            }
            out.flush();
        }

        synchronized void end() {
            if (tty && width > 0) {
                out.println();
                width = 0;
            }
        }
    }

}
