package org.ardusim.experiment.study;

import java.io.BufferedWriter;
import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;
import java.util.stream.Stream;

/**
 * Runs a {@link StudyPlan}: every run is a {@code run} of its own JVM (started with this JVM's options and class
 * path, so each run's memory is its own and the launcher's defaults apply), one at a time, its output into
 * {@code OUT/runs/<id>/}; then the study's CSV files and pictures into {@code OUT}. The load test's lags are
 * measured against a one-UAV reference flight of the same path and traffic, flown first. A run that fails is
 * recorded as failed and the study goes on. With {@code resume}, a run whose folder holds a completed run of the same
 * command (its {@value #ARGS_FILE}) is taken as it is instead of run again, so a plan of hours that was cut short (or
 * grown by more repetitions or counts) goes on where it stopped.
 */
public final class Study {
    /** One run of the study. */
    record Run(String part, String id, int uavs, boolean communications, int repetition, List<String> args) {
    }

    /** What one run gave. */
    record Done(Run run, Optional<RunFigures> figures, double wallS, String failure) {
    }

    /** In each run's folder: the run's command-line arguments, one a line, then its wall seconds (the last line). */
    static final String ARGS_FILE = "run-args.txt";

    private final StudyPlan plan;
    private final Path out;
    private final Optional<Path> sitl;
    private final Consumer<String> progress;
    private final boolean resume;
    private volatile Process running;
    /** Runs executed (not kept) so far: the ETA's basis. */
    private int ran;

    /** A study of {@code plan} writing into {@code out}; {@code sitl} the binary for the SITL part (else skipped). */
    public Study(StudyPlan plan, Path out, Optional<Path> sitl, Consumer<String> progress) {
        this(plan, out, sitl, progress, false);
    }

    /** The same, keeping the completed runs of an earlier study into {@code out} when {@code resume}. */
    public Study(StudyPlan plan, Path out, Optional<Path> sitl, Consumer<String> progress, boolean resume) {
        this.plan = plan;
        this.out = out;
        this.sitl = sitl;
        this.progress = progress;
        this.resume = resume;
    }

    /** Runs the whole plan; returns how many runs failed. */
    public int run() throws IOException, InterruptedException {
        Files.createDirectories(out.resolve("runs"));
        Thread stopper = new Thread(this::stopRunning, "ardusim-study-stop");
        Runtime.getRuntime().addShutdownHook(stopper);
        try {
            List<Done> done = new ArrayList<>();
            Map<String, Path> references = new LinkedHashMap<>();
            int planned = plannedRuns();
            long start = System.nanoTime();
            if (plan.loadtest() != null) {
                runLoadTest("loadtest", plan.loadtest(), references, done, planned, start);
            }
            if (plan.beyond() != null) {
                runLoadTest("beyond", plan.beyond(), references, done, planned, start);
            }
            if (plan.sitl() != null) {
                if (sitl.isEmpty()) {
                    progress.accept("study: SITL part skipped: no ArduCopter SITL binary (give --sitl PATH, set "
                            + "ARDUSIM_SITL or put it at sitl/arducopter)");
                } else {
                    runSitl(plan.sitl(), done, planned, start);
                }
            }
            if (plan.soak() != null) {
                StudyPlan.Soak s = plan.soak();
                double lengthM = 10 * s.minutes() * 60;
                List<String> args = loadTestArgs(s.uavs(), lengthM, 10, 5, 5, s.communications() ? 5 : 0, 705,
                        "none", s.speedup());
                done.add(execute(new Run("soak", "soak-n" + s.uavs(), s.uavs(), s.communications(), 1, args),
                        done.size(), planned, start));
            }
            StudyReport.write(plan, out, done, sitl);
            long failed = done.stream().filter(d -> d.figures().isEmpty()).count();
            progress.accept(String.format(Locale.ROOT, "study %s: %d runs, %d failed, %.1f min; results in %s",
                    plan.name(), done.size(), failed, (System.nanoTime() - start) / 60e9, out));
            return (int) failed;
        } finally {
            try {
                Runtime.getRuntime().removeShutdownHook(stopper);
            } catch (IllegalStateException e) {
                // shutting down: the hook runs
            }
        }
    }

    private int plannedRuns() {
        int n = 0;
        for (StudyPlan.LoadTest lt : new StudyPlan.LoadTest[] {plan.loadtest(), plan.beyond()}) {
            if (lt != null) {
                n += lt.communications().size() * (1 + lt.uavs().size() * lt.repetitions());
            }
        }
        if (plan.sitl() != null && sitl.isPresent()) {
            n += plan.sitl().uavs().size();
        }
        return n + (plan.soak() != null ? 1 : 0);
    }

    private void runLoadTest(String part, StudyPlan.LoadTest lt, Map<String, Path> references, List<Done> done,
            int planned, long start) throws IOException, InterruptedException {
        for (boolean comms : lt.communications()) {
            double pps = comms ? lt.packetsPerS() : 0;
            String key = referenceKey(part, lt, pps);
            Run ref = new Run(part + "-reference", part + "-ref-" + (comms ? "comms" : "quiet"), 1, comms, 0,
                    loadTestArgs(1, lt.lengthM(), lt.speedMps(), lt.altitudeM(), lt.markM(), pps, lt.packetBytes(),
                            "none", lt.speedup()));
            Done d = execute(ref, done.size(), planned, start);
            done.add(d);
            Optional<Path> folder = resultsFolder(ref);
            if (d.figures().isPresent() && folder.isPresent()
                    && Files.isRegularFile(folder.get().resolve("reference.csv"))) {
                references.put(key, folder.get().resolve("reference.csv"));
            }
        }
        for (int rep = 1; rep <= lt.repetitions(); rep++) {
            for (boolean comms : lt.communications()) {
                double pps = comms ? lt.packetsPerS() : 0;
                Path ref = references.get(referenceKey(part, lt, pps));
                for (int n : lt.uavs()) {
                    List<String> args = loadTestArgs(n, lt.lengthM(), lt.speedMps(), lt.altitudeM(), lt.markM(), pps,
                            lt.packetBytes(), ref == null ? "none" : ref.toAbsolutePath().toString(), lt.speedup());
                    String id = String.format(Locale.ROOT, "%s-n%d-%s-r%d", part, n, comms ? "comms" : "quiet", rep);
                    done.add(execute(new Run(part, id, n, comms, rep, args), done.size(), planned, start));
                }
            }
        }
    }

    /** Runs of one part with the same path and traffic share one reference flight. */
    private static String referenceKey(String part, StudyPlan.LoadTest lt, double pps) {
        return String.format(Locale.ROOT, "%s-%.0f-%.1f-%.1f-%.1f-%.1f-%d", part, lt.lengthM(), lt.speedMps(),
                lt.altitudeM(), lt.markM(), pps, lt.packetBytes());
    }

    private void runSitl(StudyPlan.Sitl s, List<Done> done, int planned, long start)
            throws IOException, InterruptedException {
        for (int n : s.uavs()) {
            Path missions = out.resolve("runs").resolve("sitl-missions-n" + n);
            writeStraightMissions(missions, n, s.lengthM());
            List<String> args = new ArrayList<>(List.of("run", "--backend", "sitl", "--sitl", sitl.get().toString(),
                    "--uavs", String.valueOf(n), "--protocol", "mission", "--missions", missions.toString(),
                    "--speedup", fmt(s.speedup()), "--set", "collision.enabled=false",
                    "--set", "output.resources=true"));
            done.add(execute(new Run("sitl", "sitl-n" + n, n, false, 1, args), done.size(), planned, start));
        }
    }

    /** {@code n} copies of a straight mission: take off to 5 m, fly {@code lengthM} north, land. */
    static void writeStraightMissions(Path dir, int n, double lengthM) throws IOException {
        Files.createDirectories(dir);
        double lat0 = 39.482;
        double lon0 = -0.346;
        double lat1 = lat0 + lengthM / 111_132.954;
        String text = String.format(Locale.ROOT, "QGC WPL 110%n"
                + "0\t1\t0\t16\t0\t0\t0\t0\t%.8f\t%.8f\t0\t1%n"
                + "1\t0\t3\t22\t0\t0\t0\t0\t0.00000000\t0.00000000\t5\t1%n"
                + "2\t0\t3\t16\t0\t0\t0\t0\t%.8f\t%.8f\t5\t1%n"
                + "3\t0\t3\t21\t0\t0\t0\t0\t%.8f\t%.8f\t0\t1%n", lat0, lon0, lat1, lon0, lat1, lon0);
        for (int i = 0; i < n; i++) {
            Files.writeString(dir.resolve(String.format(Locale.ROOT, "uav-%03d.waypoints", i + 1)), text,
                    StandardCharsets.UTF_8);
        }
    }

    private static List<String> loadTestArgs(int n, double lengthM, double speed, double alt, double mark,
            double pps, int bytes, String reference, double speedup) {
        List<String> a = new ArrayList<>(List.of("run", "--uavs", String.valueOf(n), "--protocol", "loadtest",
                "--speedup", fmt(speedup), "--set", "collision.enabled=false", "--set", "output.resources=true"));
        for (String[] kv : new String[][] {{"lengthM", fmt(lengthM)}, {"speedMps", fmt(speed)},
            {"altitudeM", fmt(alt)}, {"markM", fmt(mark)}, {"packetsPerS", fmt(pps)},
            {"packetBytes", String.valueOf(bytes)}, {"reference", reference}}) {
            a.add("--set");
            a.add("protocol.options." + kv[0] + "=" + kv[1]);
        }
        return a;
    }

    private Optional<Path> resultsFolder(Run r) throws IOException {
        Path dir = out.resolve("runs").resolve(r.id());
        if (!Files.isDirectory(dir)) {
            return Optional.empty();
        }
        try (Stream<Path> s = Files.list(dir)) {
            return s.filter(p -> Files.isDirectory(p) && Files.isRegularFile(p.resolve("summary.json")))
                    .sorted().reduce((a, b) -> b);
        }
    }

    private Done execute(Run r, int index, int planned, long start) throws IOException, InterruptedException {
        double elapsedMin = (System.nanoTime() - start) / 60e9;
        String eta = ran == 0 ? "" : String.format(Locale.ROOT, " · about %.0f min left",
                elapsedMin / ran * (planned - index));   // runs kept from an earlier study took no time
        Path dir = out.resolve("runs").resolve(r.id());
        if (resume) {
            Optional<Done> kept = kept(r, dir);
            if (kept.isPresent()) {
                progress.accept(String.format(Locale.ROOT, "study %s: run %d/%d %s kept from the earlier study",
                        plan.name(), index + 1, planned, r.id()));
                return kept.get();
            }
        }
        progress.accept(String.format(Locale.ROOT, "study %s: run %d/%d %s (%d UAV%s%s)%s", plan.name(), index + 1,
                planned, r.id(), r.uavs(), r.uavs() == 1 ? "" : "s", r.communications() ? ", communications" : "",
                eta));
        if (Files.isDirectory(dir)) {
            deleteTree(dir);   // a run of an earlier study of the same name: replaced, never mixed
        }
        Files.createDirectories(dir);
        List<String> cmd = new ArrayList<>();
        cmd.add(ProcessHandle.current().info().command().orElse("java"));
        cmd.addAll(ManagementFactory.getRuntimeMXBean().getInputArguments().stream()
                .filter(a -> !a.startsWith("-agentlib") && !a.startsWith("-javaagent")).toList());
        cmd.add("-cp");
        cmd.add(System.getProperty("java.class.path"));
        cmd.add("org.ardusim.cli.Main");
        cmd.addAll(r.args());
        cmd.add("--output");
        cmd.add(dir.toString());
        long t0 = System.nanoTime();
        ran++;
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).redirectOutput(dir.resolve("console.txt")
                .toFile()).start();
        running = p;
        int exit;
        try {
            exit = p.waitFor();
        } finally {
            running = null;
            if (p.isAlive()) {
                p.destroy();
                if (!p.waitFor(10, TimeUnit.SECONDS)) {
                    p.destroyForcibly();
                }
            }
        }
        double wallS = (System.nanoTime() - t0) / 1e9;
        Optional<Path> folder = resultsFolder(r);
        if (folder.isEmpty()) {
            return new Done(r, Optional.empty(), wallS, "exit " + exit + ": " + lastLine(dir.resolve("console.txt")));
        }
        try {
            RunFigures f = RunFigures.read(folder.get());
            if (exit == 0) {
                List<String> lines = new ArrayList<>(r.args());
                lines.add(keptWallText(wallS));
                Files.write(dir.resolve(ARGS_FILE), lines, StandardCharsets.UTF_8);
            }
            return new Done(r, Optional.of(f), wallS, exit == 0 ? "" : "exit " + exit);
        } catch (IOException | RuntimeException e) {
            return new Done(r, Optional.empty(), wallS, "unreadable results: " + e.getMessage());
        }
    }

    /**
     * The earlier run in {@code dir} when it ran exactly {@code r}'s arguments, ended with exit 0 and its results
     * read: that run's figures and wall time. Anything else (no such run, another command, a run cut short) runs again.
     */
    private Optional<Done> kept(Run r, Path dir) throws IOException {
        Path args = dir.resolve(ARGS_FILE);
        if (!Files.isRegularFile(args)) {
            return Optional.empty();
        }
        List<String> lines = Files.readAllLines(args, StandardCharsets.UTF_8);
        if (lines.size() != r.args().size() + 1 || !lines.subList(0, r.args().size()).equals(r.args())) {
            return Optional.empty();
        }
        Optional<Path> folder = resultsFolder(r);
        if (folder.isEmpty()) {
            return Optional.empty();
        }
        try {
            double wallS = keptWall(lines.get(lines.size() - 1));
            return Optional.of(new Done(r, Optional.of(RunFigures.read(folder.get())), wallS, ""));
        } catch (IOException | RuntimeException e) {
            return Optional.empty();
        }
    }

    /**
     * A run's wall time as its arguments file keeps it: exactly, so a kept run's row in runs.csv rounds it as the
     * first study did (kept to 3 decimals, 6.3496 came back as 6.350 and its row read 6.4 instead of 6.3).
     */
    static String keptWallText(double wallS) {
        return Double.toString(wallS);
    }

    /** The wall time {@link #keptWallText} wrote. */
    static double keptWall(String text) {
        return Double.parseDouble(text);
    }

    private void stopRunning() {
        Process p = running;
        if (p != null && p.isAlive()) {
            p.destroy();   // the child's own Ctrl-C path: it stops its vehicles and writes what it has
            try {
                if (!p.waitFor(20, TimeUnit.SECONDS)) {
                    p.destroyForcibly();
                }
            } catch (InterruptedException e) {
                p.destroyForcibly();
            }
        }
    }

    private static String lastLine(Path f) {
        try {
            List<String> lines = Files.readAllLines(f, StandardCharsets.UTF_8);
            for (int i = lines.size() - 1; i >= 0; i--) {
                if (!lines.get(i).isBlank()) {
                    return lines.get(i).strip();
                }
            }
        } catch (IOException e) {
            return "(no console output)";
        }
        return "(no console output)";
    }

    private static void deleteTree(Path dir) throws IOException {
        try (Stream<Path> s = Files.walk(dir)) {
            for (Path p : s.sorted(java.util.Comparator.reverseOrder()).toList()) {
                Files.delete(p);
            }
        }
    }

    static String fmt(double v) {
        return v == Math.rint(v) ? String.valueOf((long) v) : String.valueOf(v);
    }

    static void writeCsv(Path f, String header, List<String> rows) throws IOException {
        try (BufferedWriter w = Files.newBufferedWriter(f, StandardCharsets.UTF_8)) {
            w.write(header);
            w.write('\n');
            for (String r : rows) {
                w.write(r);
                w.write('\n');
            }
        }
    }
}
