package org.ardusim.experiment.output;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.List;
import java.util.Map;
import java.util.SortedMap;
import java.util.TreeMap;
import org.ardusim.experiment.config.ExperimentConfig;
import org.ardusim.mission.KmlFile;
import org.ardusim.mission.Mission;

/**
 * Writes a run's files into its {@link ResultsFolder} (every file and column in docs/results.md), then
 * {@link #finish()}es it. The runner calls, in any order: {@link #writeConfig}, {@link #writeMissions},
 * {@link #writePaths} (or streams with {@link #pathWriter(int)} and calls {@link #writeMobility}), the protocol's
 * own files in {@link #dir()}, {@link #appendLog}, {@link #writeSummary} — and last {@link #finish()}. If it
 * never gets to {@code finish()}, the folder keeps its {@code .incomplete} name.
 */
public final class ResultsWriter {
    public static final String CONFIG = "config.json";
    public static final String SUMMARY = "summary.json";
    public static final String REPORT = "report.txt";
    public static final String PATHS_KML = "paths.kml";
    public static final String MISSIONS_KML = "missions.kml";
    public static final String NS2 = "mobility.ns2";
    public static final String BONNMOTION = "mobility.bonnmotion";
    public static final String BONNMOTION_PARAMS = "mobility.params";
    public static final String LOG = "run.log";

    private final ResultsFolder folder;

    public ResultsWriter(ResultsFolder folder) {
        this.folder = folder;
    }

    public ResultsFolder folder() {
        return folder;
    }

    /** The folder files go into now (for the protocol's extra files). */
    public Path dir() {
        return folder.dir();
    }

    /** config.json: the configuration, complete and loadable as is by {@link ExperimentConfig#load(Path)}. */
    public Path writeConfig(ExperimentConfig config) throws IOException {
        Path f = folder.file(CONFIG);
        Files.writeString(f, config.toJson(), StandardCharsets.UTF_8);
        return f;
    }

    /** missions.kml: the planned missions (as {@link KmlFile#format(List)} writes them); nothing when none. */
    public void writeMissions(List<Mission> missions) throws IOException {
        if (!missions.isEmpty()) {
            KmlFile.write(folder.file(MISSIONS_KML), missions);
        }
    }

    /** Every UAV's {@code path_<id>.csv}, then paths.kml and the mobility traces, from paths held in memory. */
    public void writePaths(Map<Integer, List<PathSample>> paths, long seed) throws IOException {
        for (var e : new TreeMap<>(paths).entrySet()) {
            PathCsv.write(folder.file(PathCsv.fileName(e.getKey())), e.getValue());
        }
        writeMobility(paths, seed);
    }

    /** A streaming writer for one UAV's {@code path_<id>.csv}, to fill during the run; the caller closes it. */
    public PathCsv.Writer pathWriter(int uav) throws IOException {
        return new PathCsv.Writer(folder.file(PathCsv.fileName(uav)));
    }

    /** paths.kml, mobility.ns2, mobility.bonnmotion and mobility.params (the CSVs are not touched). */
    public void writeMobility(Map<Integer, List<PathSample>> paths, long seed) throws IOException {
        SortedMap<Integer, List<PathSample>> sorted = new TreeMap<>(paths);
        PathsKml.write(folder.file(PATHS_KML), sorted);
        MobilityFrame frame = MobilityFrame.of(sorted);
        Ns2Mobility.write(folder.file(NS2), sorted, frame);
        BonnMotionMobility.write(folder.file(BONNMOTION), folder.file(BONNMOTION_PARAMS), sorted, frame, seed);
    }

    /** summary.json and report.txt. */
    public void writeSummary(RunSummary summary) throws IOException {
        Files.writeString(folder.file(SUMMARY), SummaryJson.format(summary), StandardCharsets.UTF_8);
        Files.writeString(folder.file(REPORT), ReportText.format(summary), StandardCharsets.UTF_8);
    }

    /** Appends a log file's content to run.log (created if missing); may be called more than once. */
    public Path appendLog(Path logFile) throws IOException {
        Path f = folder.file(LOG);
        try (InputStream in = Files.newInputStream(logFile);
                OutputStream out = Files.newOutputStream(f, StandardOpenOption.CREATE, StandardOpenOption.APPEND)) {
            in.transferTo(out);
        }
        return f;
    }

    /** Appends lines to run.log (created if missing). */
    public Path appendLog(List<String> lines) throws IOException {
        Path f = folder.file(LOG);
        Files.write(f, lines, StandardCharsets.UTF_8, StandardOpenOption.CREATE, StandardOpenOption.APPEND);
        return f;
    }

    /** Renames the folder to its final name; returns it. */
    public Path finish() throws IOException {
        return folder.finish();
    }
}
