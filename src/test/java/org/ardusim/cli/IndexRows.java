package org.ardusim.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.ardusim.experiment.output.BatchIndex;

/**
 * A batch's index.csv as rows of column → value, for comparing two indexes of the same seeded sweep run in two
 * ways (one job or several, whole or sharded and merged). The sweeps compared run in virtual time, where a run is
 * a function of its configuration and seed; {@link #WALL_TIMING} is the one list of the columns left out of such
 * comparisons.
 */
final class IndexRows {
    /**
     * The columns that differ between two runs of one seeded configuration even in virtual time, and why:
     * {@code folder}, the results folder, is named by the run's wall-clock start time (and, in a merged index,
     * lies inside its shard's folder). Every other column is compared: the run's place, repetition, varied values,
     * seed, outcome and its reason, test duration, UAVs, collisions and radio counts.
     */
    static final List<String> WALL_TIMING = List.of("folder");

    private IndexRows() {
    }

    /** Every row of {@code csv}, in file order, as column → value. */
    static List<Map<String, String>> all(Path csv) throws IOException {
        List<String> lines = Files.readAllLines(csv);
        List<String> header = BatchIndex.fields(lines.get(0));
        List<Map<String, String>> rows = new ArrayList<>();
        for (String line : lines.subList(1, lines.size())) {
            if (line.isBlank()) {
                continue;
            }
            List<String> f = BatchIndex.fields(line);
            Map<String, String> row = new LinkedHashMap<>();
            for (int i = 0; i < header.size(); i++) {
                row.put(header.get(i), i < f.size() ? f.get(i) : "");
            }
            rows.add(row);
        }
        return rows;
    }

    /** {@link #all} without the {@link #WALL_TIMING} columns. */
    static List<Map<String, String>> comparable(Path csv) throws IOException {
        List<Map<String, String>> rows = all(csv);
        for (Map<String, String> r : rows) {
            WALL_TIMING.forEach(r::remove);
        }
        return rows;
    }

    /** The header of {@code csv}. */
    static List<String> header(Path csv) throws IOException {
        return BatchIndex.fields(Files.readAllLines(csv).get(0));
    }
}
