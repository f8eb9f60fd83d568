package org.ardusim.experiment.output;

import com.google.gson.Gson;
import com.google.gson.GsonBuilder;
import com.google.gson.JsonParseException;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;

/**
 * A batch's {@code index.csv} (one row per run: its place in the sweep, its varied values, its outcome and key
 * figures, docs/user-guide.md) and, beside it, {@code index.json}: which sweep and which part of it the index is
 * of ({@link Manifest}), so that {@link BatchMerge} can put shards back together and refuse pieces of different
 * sweeps. Both are rewritten whole (a temporary file, then a rename), so neither is ever half written; each write
 * of the CSV rewrites {@link BatchIndexHtml} too.
 */
public final class BatchIndex {
    /** The index file, in the batch's output folder (or its shard's folder). */
    public static final String CSV = "index.csv";
    /** The manifest file, beside the index. */
    public static final String MANIFEST = "index.json";
    /** The column of a run's 0-based place in the sweep: the same in a shard, a merge and the whole sweep. */
    public static final String RUN_COLUMN = "run";
    /** The column of a run's results folder, relative to the index. */
    public static final String FOLDER_COLUMN = BatchIndexHtml.FOLDER_COLUMN;
    private static final List<String> AFTER_VALUES = List.of("seed", "outcome", "outcome_reason", FOLDER_COLUMN,
            "test_duration_s", "uavs", "collisions", "radio_sent", "radio_delivered");
    private static final Gson GSON = new GsonBuilder().setPrettyPrinting().disableHtmlEscaping().create();

    private BatchIndex() {
    }

    /**
     * What an index is of, as {@code index.json} says it.
     *
     * @param sweep      the sweep's fingerprint (the same for every shard of one batch file run with the same flags)
     * @param batchFile  the batch file as given on the command line (for messages only)
     * @param sweepRuns  runs in the whole sweep
     * @param shard      which shard, {@code I/N} ({@code 0/1} for the whole sweep)
     * @param missing    runs of the sweep known to be absent from a merged index ({@code --allow-missing})
     * @param version    the ArduSim version that wrote it (for the reader; not checked)
     */
    public record Manifest(String sweep, String batchFile, int sweepRuns, String shard, List<Integer> missing,
            String version) {
        public Manifest {
            missing = missing == null ? List.of() : List.copyOf(missing);
        }

        /** The shard's N (1 for the whole sweep). */
        public int shardCount() {
            return Integer.parseInt(shard.substring(shard.indexOf('/') + 1));
        }

        /** The shard's I. */
        public int shardIndex() {
            return Integer.parseInt(shard.substring(0, shard.indexOf('/')));
        }

        /** Whether run {@code run} of the sweep belongs to this shard. */
        public boolean contains(int run) {
            return run % shardCount() == shardIndex() && !missing.contains(run);
        }
    }

    /** The header: {@code run,repetition,<each varied key>,seed,outcome,outcome_reason,folder,...}. */
    public static String header(List<String> parameters) {
        List<String> h = new ArrayList<>(List.of(RUN_COLUMN, "repetition"));
        h.addAll(parameters);
        h.addAll(AFTER_VALUES);
        return String.join(",", h.stream().map(BatchIndex::csv).toList());
    }

    /**
     * One run's row.
     *
     * @param run        its 0-based place in the sweep
     * @param repetition its 0-based repetition
     * @param values     the varied keys' values, in the header's order
     * @param seed       its {@code simulation.seed}
     * @param outcome    how it ended
     * @param reason     why (one line)
     * @param folder     its results folder's name, empty when none was written
     * @param summary    its summary, when it has one
     */
    public static String row(int run, int repetition, List<String> values, long seed, Outcome outcome,
            String reason, String folder, Optional<RunSummary> summary) {
        List<String> c = new ArrayList<>();
        c.add(String.valueOf(run));
        c.add(String.valueOf(repetition));
        c.addAll(values);
        c.add(String.valueOf(seed));
        c.add(outcome.name());
        c.add(reason);
        c.add(folder);
        c.add(summary.map(s -> String.format(Locale.ROOT, "%.3f", s.testDurationS())).orElse(""));
        c.add(summary.map(s -> String.valueOf(s.uavs().size())).orElse(""));
        c.add(summary.map(s -> String.valueOf(s.collisions().size())).orElse(""));
        c.add(summary.map(s -> String.valueOf(s.radio().total().getOrDefault("sent", 0L))).orElse(""));
        c.add(summary.map(s -> String.valueOf(s.radio().total().getOrDefault("delivered", 0L))).orElse(""));
        return String.join(",", c.stream().map(BatchIndex::csv).toList());
    }

    /** A CSV field: quoted when it holds a comma, a quote or a line break (a line break becomes a space). */
    public static String csv(String s) {
        if (s == null) {
            return "";
        }
        return s.contains(",") || s.contains("\"") || s.contains("\n")
                ? "\"" + s.replace("\"", "\"\"").replace("\n", " ") + "\"" : s;
    }

    /** The fields of one index line. */
    public static List<String> fields(String line) {
        return CsvColumns.split(line);
    }

    /**
     * Rewrites {@code dir/index.csv} whole from its lines (the header first), then {@code index.html} from it.
     * Creates {@code dir} when needed.
     */
    public static Path write(Path dir, List<String> lines) throws IOException {
        Files.createDirectories(dir);
        Path csv = dir.resolve(CSV);
        replace(csv, String.join("\n", lines) + "\n");
        BatchIndexHtml.write(csv);
        return csv;
    }

    /** Writes {@code dir/index.json}. */
    public static void writeManifest(Path dir, Manifest m) throws IOException {
        Files.createDirectories(dir);
        replace(dir.resolve(MANIFEST), GSON.toJson(m) + "\n");
    }

    /**
     * Reads {@code dir/index.json}; a missing or unreadable one is an IOException saying so in one line.
     */
    public static Manifest readManifest(Path dir) throws IOException {
        Path f = dir.resolve(MANIFEST);
        String text;
        try {
            text = Files.readString(f, StandardCharsets.UTF_8);
        } catch (NoSuchFileException e) {
            throw new IOException(dir + " is not a batch results folder: it has no " + MANIFEST
                    + " (ardusim batch writes one beside " + CSV + ")");
        }
        Manifest m;
        try {
            m = GSON.fromJson(text, Manifest.class);
        } catch (JsonParseException e) {
            throw new IOException(f + ": not a batch manifest (" + e.getMessage() + ")");
        }
        if (m == null || m.sweep() == null || m.shard() == null || !m.shard().matches("\\d+/\\d+")
                || m.sweepRuns() < 0) {
            throw new IOException(f + ": not a batch manifest (sweep, sweepRuns and shard I/N expected)");
        }
        return new Manifest(m.sweep(), m.batchFile(), m.sweepRuns(), m.shard(), m.missing(), m.version());
    }

    private static void replace(Path file, String text) throws IOException {
        Path tmp = file.resolveSibling(file.getFileName() + ".tmp");
        Files.writeString(tmp, text, StandardCharsets.UTF_8);
        Files.move(tmp, file, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
    }
}
