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
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.ardusim.experiment.config.ConfigException;
import org.ardusim.experiment.config.ConfigKey;
import org.ardusim.experiment.config.ConfigKeys;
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
     * The keys left out of {@link #fingerprint()}: where a run's results go and which ports its vehicles use, not
     * what it simulates (shards of one sweep may write to different folders and machines' ports differ).
     */
    public static final List<String> NOT_FINGERPRINTED = List.of(ConfigKeys.OUTPUT_FOLDER.name(),
            ConfigKeys.UAVS_BASE_PORT.name());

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
        return load(file, Map.of());
    }

    /**
     * Reads and expands a batch file with {@code overrides} (key to value as text, e.g. from command-line flags)
     * set on its base before the runs are expanded: so a seed override still gives repetition r seed + r. A key
     * both overridden and varied is refused.
     */
    public static Sweep load(Path file, Map<String, String> overrides) throws ConfigException {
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
        base = base.withAll(overrides);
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
                if (overrides.containsKey(e.getKey())) {
                    throw new ConfigException(file + ": " + e.getKey() + " is varied by the batch file and set on "
                            + "the command line: keep one of them");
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

    /**
     * What identifies the sweep, as 16 hexadecimal digits: a SHA-256 of the varied keys and, for every run in order,
     * its index, repetition, values and every configuration key's value (and whether it was given) but those of
     * {@link #NOT_FINGERPRINTED}. The same batch file with the same flags gives the same fingerprint on any
     * machine; another file, another flag, a changed base or another number of repetitions gives another.
     */
    public String fingerprint() {
        StringBuilder b = new StringBuilder("ardusim-sweep-1\n");
        b.append("parameters=").append(String.join("\u001f", parameters)).append('\n');
        for (Run r : runs) {
            b.append("run=").append(r.index()).append(" repetition=").append(r.repetition()).append('\n');
            r.values().forEach((k, v) -> b.append("vary ").append(k).append('=').append(v).append('\n'));
            for (ConfigKey k : ConfigKeys.all()) {
                if (NOT_FINGERPRINTED.contains(k.name())) {
                    continue;
                }
                b.append(k.name()).append(r.config().isExplicit(k.name()) ? "=!" : "=")
                        .append(r.config().getText(k.name())).append('\n');
            }
        }
        try {
            byte[] hash = MessageDigest.getInstance("SHA-256").digest(b.toString()
                    .getBytes(StandardCharsets.UTF_8));
            StringBuilder hex = new StringBuilder();
            for (int i = 0; i < 8; i++) {
                hex.append(String.format("%02x", hash[i]));
            }
            return hex.toString();
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("no SHA-256 in this JVM", e);   // every Java SE platform has it
        }
    }
}
