package org.ardusim.experiment;

import com.google.gson.JsonArray;
import com.google.gson.JsonElement;
import com.google.gson.JsonObject;
import com.google.gson.JsonParseException;
import com.google.gson.JsonParser;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.ardusim.experiment.config.ConfigException;
import org.ardusim.experiment.config.ExperimentConfig;

/**
 * A batch file: a base configuration, parameters to vary and repetitions, expanded into one run per combination
 * and repetition (the cartesian product, first parameter varying slowest; repetitions innermost). JSON:
 *
 * <pre>
 * {
 *   "base": "base.json",                     // a configuration file (relative to the batch file) or an object
 *   "vary": {"radio.model": ["UNRESTRICTED", "FIXED_RANGE"], "uavs.count": [2, 4]},
 *   "repetitions": 2                         // default 1; repetition r runs with seed = base seed + r
 * }
 * </pre>
 *
 * Every combination is checked (key known, value of the right type and range) before the first run starts.
 *
 * @param runs the expanded runs, in order
 * @param parameters the varied keys, in file order
 */
public record Sweep(List<Run> runs, List<String> parameters) {

    /**
     * One run of the sweep.
     *
     * @param index      0-based position in the sweep
     * @param values     the varied keys and their values as text
     * @param repetition 0-based repetition
     * @param config     the complete configuration
     */
    public record Run(int index, Map<String, String> values, int repetition, ExperimentConfig config) {
    }

    /** Reads and expands a batch file; every problem is one line of the exception. */
    public static Sweep load(Path file) throws ConfigException {
        String text;
        try {
            text = Files.readString(file, StandardCharsets.UTF_8);
        } catch (NoSuchFileException e) {
            throw new ConfigException(file + ": no such batch file");
        } catch (IOException e) {
            throw new ConfigException(file + ": cannot be read (" + e.getMessage() + ")");
        }
        JsonObject root;
        try {
            JsonElement e = JsonParser.parseString(text);
            if (!e.isJsonObject()) {
                throw new ConfigException(file + ": a batch file is a JSON object with base, vary and repetitions");
            }
            root = e.getAsJsonObject();
        } catch (JsonParseException e) {
            throw new ConfigException(file + ": malformed JSON: " + ExperimentRunner.oneLine(e));
        }
        for (String k : root.keySet()) {
            if (!List.of("base", "vary", "repetitions").contains(k)) {
                throw new ConfigException(file + ": unknown member '" + k + "' (known: base, vary, repetitions)");
            }
        }
        ExperimentConfig base = ExperimentConfig.defaults();
        JsonElement b = root.get("base");
        if (b != null && b.isJsonPrimitive()) {
            Path p = Path.of(b.getAsString());
            base = ExperimentConfig.load(p.isAbsolute() || file.getParent() == null ? p : file.getParent().resolve(p));
        } else if (b != null && b.isJsonObject()) {
            base = ExperimentConfig.parse(file + " (base)", b.toString());
        } else if (b != null && !b.isJsonNull()) {
            throw new ConfigException(file + ": base must be a configuration file name or object");
        }
        int repetitions = 1;
        if (root.has("repetitions")) {
            try {
                repetitions = root.get("repetitions").getAsInt();
            } catch (RuntimeException e) {
                throw new ConfigException(file + ": repetitions must be an integer");
            }
            if (repetitions < 1 || repetitions > 10_000) {
                throw new ConfigException(file + ": repetitions must be 1..10000, got " + repetitions);
            }
        }
        Map<String, List<String>> vary = new LinkedHashMap<>();
        if (root.has("vary")) {
            if (!root.get("vary").isJsonObject()) {
                throw new ConfigException(file + ": vary must be an object of key: [values]");
            }
            for (var e : root.getAsJsonObject("vary").entrySet()) {
                if (!e.getValue().isJsonArray() || e.getValue().getAsJsonArray().isEmpty()) {
                    throw new ConfigException(file + ": vary." + e.getKey() + " must be a non-empty array of values");
                }
                List<String> values = new ArrayList<>();
                for (JsonElement v : (JsonArray) e.getValue()) {
                    values.add(v.isJsonPrimitive() ? v.getAsString() : v.isJsonNull() ? "none" : v.toString());
                }
                vary.put(e.getKey(), values);
            }
        }
        List<Map<String, String>> combos = new ArrayList<>();
        combos.add(new LinkedHashMap<>());
        for (var e : vary.entrySet()) {
            List<Map<String, String>> next = new ArrayList<>();
            for (Map<String, String> c : combos) {
                for (String v : e.getValue()) {
                    Map<String, String> m = new LinkedHashMap<>(c);
                    m.put(e.getKey(), v);
                    next.add(m);
                }
            }
            combos = next;
        }
        List<Run> runs = new ArrayList<>();
        List<String> problems = new ArrayList<>();
        for (Map<String, String> c : combos) {
            for (int r = 0; r < repetitions; r++) {
                try {
                    ExperimentConfig cfg = base.withAll(c);
                    if (repetitions > 1) {
                        cfg = cfg.withValue("simulation.seed", cfg.simulation().seed() + r);
                    }
                    for (String p : ExperimentChecks.problems(cfg)) {
                        problems.add(file + ": run " + runs.size() + " " + c + ": " + p);
                    }
                    runs.add(new Run(runs.size(), java.util.Collections.unmodifiableMap(new LinkedHashMap<>(c)), r, cfg));
                } catch (ConfigException e) {
                    for (String p : e.problems()) {
                        problems.add(file + ": " + c + ": " + p);
                    }
                    runs.add(null);
                }
            }
        }
        if (!problems.isEmpty()) {
            throw new ConfigException(problems.stream().distinct().toList());
        }
        return new Sweep(List.copyOf(runs), List.copyOf(vary.keySet()));
    }
}
