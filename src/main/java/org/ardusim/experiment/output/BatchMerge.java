package org.ardusim.experiment.output;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.TreeMap;
import java.util.TreeSet;

/**
 * {@code batch --merge DIR...}: one {@code index.csv} (and {@code index.html}, {@code index.json}) from the folders
 * of a sweep's shards, rows in the sweep's run order, as the whole sweep run at once writes it — but for the
 * {@code folder} column, which points from the merged index into each shard's folder
 * ({@code shard-1-of-4/2026-...}). Refused, in one line, and nothing written: folders that are not batch results,
 * shards of different sweeps (their {@link BatchIndex.Manifest#sweep() fingerprints} differ), a folder given twice,
 * a run in two shards, and — unless {@code allowMissing} — runs of the sweep in none of them (naming them and the
 * shards they belong to).
 */
public final class BatchMerge {

    private BatchMerge() {
    }

    /** Why nothing was merged: one line. */
    public static final class Refused extends Exception {
        public Refused(String message) {
            super(message);
        }
    }

    /**
     * What was merged.
     *
     * @param index     the merged index.csv
     * @param rows      runs in it
     * @param sweepRuns runs in the sweep
     * @param missing   runs of the sweep not in it (empty unless allowed)
     */
    public record Merged(Path index, int rows, int sweepRuns, List<Integer> missing) {
    }

    private record Piece(Path dir, BatchIndex.Manifest manifest, String header, Map<Integer, List<String>> rows) {
    }

    /**
     * The folder the merged index goes into when none is given: the shards' common parent folder (where
     * {@code batch --shard} put them), empty when they have none in common.
     */
    public static Optional<Path> defaultOutput(List<Path> dirs) {
        Path parent = null;
        for (Path d : dirs) {
            Path p = d.toAbsolutePath().normalize().getParent();
            if (p == null || (parent != null && !parent.equals(p))) {
                return Optional.empty();
            }
            parent = p;
        }
        return Optional.ofNullable(parent);
    }

    /**
     * Merges the shards in {@code dirs} into {@code out}.
     *
     * @throws Refused     when they cannot be merged (one line, nothing written)
     * @throws IOException when a file cannot be read or written
     */
    public static Merged merge(List<Path> dirs, Path out, boolean allowMissing, String version)
            throws Refused, IOException {
        if (dirs.isEmpty()) {
            throw new Refused("no shard folders to merge");
        }
        List<Piece> pieces = new ArrayList<>();
        Map<Path, Path> seen = new LinkedHashMap<>();
        Path outReal = out.toAbsolutePath().normalize();
        for (Path d : dirs) {
            if (!Files.isDirectory(d)) {
                throw new Refused(d + ": no such folder");
            }
            Path real = d.toRealPath();
            if (seen.containsKey(real)) {
                throw new Refused(d + " is given twice: give each shard folder once");
            }
            seen.put(real, d);
            if (d.toAbsolutePath().normalize().equals(outReal)) {
                throw new Refused("the merged index would replace the one of shard " + d
                        + ": choose another --output");
            }
            pieces.add(read(d));
        }
        Piece first = pieces.get(0);
        for (Piece p : pieces) {
            if (!p.manifest().sweep().equals(first.manifest().sweep())) {
                throw new Refused("shards of different sweeps: " + describe(first) + ", " + describe(p)
                        + ": merge only shards run with the same batch file and flags");
            }
            if (p.manifest().sweepRuns() != first.manifest().sweepRuns() || !p.header().equals(first.header())) {
                throw new Refused("shards of different sweeps: " + first.dir() + " and " + p.dir()
                        + " have different index.csv columns or run counts");
            }
        }
        int sweepRuns = first.manifest().sweepRuns();
        TreeMap<Integer, List<String>> rows = new TreeMap<>();
        Map<Integer, Path> from = new LinkedHashMap<>();
        List<String> columns = BatchIndex.fields(first.header());
        int folderAt = columns.indexOf(BatchIndex.FOLDER_COLUMN);
        for (Piece p : pieces) {
            for (var e : p.rows().entrySet()) {
                int run = e.getKey();
                if (run < 0 || run >= sweepRuns) {
                    throw new Refused(p.dir().resolve(BatchIndex.CSV) + ": run " + run + " is not one of the sweep's "
                            + sweepRuns + " (0.." + (sweepRuns - 1) + ")");
                }
                Path other = from.putIfAbsent(run, p.dir());
                if (other != null) {
                    throw new Refused("run " + run + " is in both " + other + " and " + p.dir()
                            + ": overlapping shards (give each shard once)");
                }
                List<String> f = new ArrayList<>(e.getValue());
                if (folderAt >= 0 && folderAt < f.size() && !f.get(folderAt).isEmpty()) {
                    f.set(folderAt, relative(outReal, p.dir().toAbsolutePath().normalize().resolve(f.get(folderAt))));
                }
                rows.put(run, f);
            }
        }
        List<Integer> missing = new ArrayList<>();
        for (int r = 0; r < sweepRuns; r++) {
            if (!rows.containsKey(r)) {
                missing.add(r);
            }
        }
        if (!missing.isEmpty() && !allowMissing) {
            throw new Refused(missingLine(missing, sweepRuns, pieces)
                    + ": run what is missing and merge again, or add --allow-missing to merge what there is");
        }
        List<String> lines = new ArrayList<>();
        lines.add(first.header());
        for (List<String> f : rows.values()) {
            lines.add(String.join(",", f.stream().map(BatchIndex::csv).toList()));
        }
        Path index = BatchIndex.write(outReal, lines);
        BatchIndex.Manifest m = first.manifest();
        BatchIndex.writeManifest(outReal, new BatchIndex.Manifest(m.sweep(), m.batchFile(), sweepRuns, "0/1",
                missing, version));
        return new Merged(index, rows.size(), sweepRuns, List.copyOf(missing));
    }

    private static Piece read(Path dir) throws Refused, IOException {
        BatchIndex.Manifest m;
        try {
            m = BatchIndex.readManifest(dir);
        } catch (IOException e) {
            throw new Refused(e.getMessage());
        }
        List<String> lines;
        try {
            lines = Files.readAllLines(dir.resolve(BatchIndex.CSV));
        } catch (NoSuchFileException e) {
            throw new Refused(dir + " has " + BatchIndex.MANIFEST + " but no " + BatchIndex.CSV);
        }
        if (lines.isEmpty()) {
            throw new Refused(dir.resolve(BatchIndex.CSV) + " is empty (not even its header)");
        }
        Map<Integer, List<String>> rows = new LinkedHashMap<>();
        for (String line : lines.subList(1, lines.size())) {
            if (line.isBlank()) {
                continue;
            }
            List<String> f = BatchIndex.fields(line);
            int run;
            try {
                run = Integer.parseInt(f.get(0));
            } catch (NumberFormatException e) {
                throw new Refused(dir.resolve(BatchIndex.CSV) + ": a row without a run number: " + line);
            }
            if (rows.put(run, f) != null) {
                throw new Refused(dir.resolve(BatchIndex.CSV) + ": run " + run + " twice");
            }
        }
        return new Piece(dir, m, lines.get(0), rows);
    }

    private static String describe(Piece p) {
        String file = p.manifest().batchFile() == null ? "" : ", batch file " + p.manifest().batchFile();
        return p.dir() + " (sweep " + p.manifest().sweep() + file + ")";
    }

    /** {@code runs 3, 7 of 8 missing (shard 3/4 not given; results/shard-1-of-4 cut short)}. */
    private static String missingLine(List<Integer> missing, int sweepRuns, List<Piece> pieces) {
        List<String> shown = new ArrayList<>();
        for (int i = 0; i < missing.size() && i < 10; i++) {
            shown.add(String.valueOf(missing.get(i)));
        }
        String list = String.join(", ", shown) + (missing.size() > 10 ? ", … (" + missing.size() + " in all)" : "");
        TreeSet<String> cutShort = new TreeSet<>();
        TreeSet<Integer> notGiven = new TreeSet<>();
        boolean inNone = false;
        int n = pieces.get(0).manifest().shardCount();
        boolean sameN = pieces.stream().allMatch(p -> p.manifest().shardCount() == n);
        for (int r : missing) {
            Optional<Piece> owner = pieces.stream().filter(p -> p.manifest().contains(r)).findFirst();
            if (owner.isPresent()) {
                cutShort.add(owner.get().dir().toString());
            } else if (sameN && n > 1) {
                notGiven.add(r % n);
            } else {
                inNone = true;
            }
        }
        List<String> why = new ArrayList<>();
        if (!notGiven.isEmpty()) {
            why.add((notGiven.size() == 1 ? "shard " : "shards ") + String.join(", ",
                    notGiven.stream().map(i -> i + "/" + n).toList()) + " not given");
        }
        if (inNone) {
            why.add("in none of the shards given");
        }
        if (!cutShort.isEmpty()) {
            why.add(String.join(", ", cutShort) + " cut short");
        }
        return (missing.size() == 1 ? "run " : "runs ") + list + " of " + sweepRuns + " missing"
                + (why.isEmpty() ? "" : " (" + String.join("; ", why) + ")");
    }

    /** {@code to} relative to the folder {@code from}, with {@code /} separators. */
    private static String relative(Path from, Path to) {
        Path rel = from.relativize(to);
        List<String> parts = new ArrayList<>();
        for (Path part : rel) {
            parts.add(part.toString());
        }
        return String.join("/", parts);
    }
}
