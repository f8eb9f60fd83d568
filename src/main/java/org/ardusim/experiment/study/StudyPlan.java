package org.ardusim.experiment.study;

import com.google.gson.JsonElement;
import com.google.gson.JsonObject;
import com.google.gson.JsonParseException;
import com.google.gson.JsonParser;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;

/**
 * What a scalability study runs, read from a JSON plan file (scripts/study-plans/): the paper's section-4 load
 * test on the embedded vehicles for each UAV count, without and with communications, a number of times; the
 * SITL backend's scale on a mission; a soak. Every part is optional; an unknown key or a bad value is refused
 * with one line naming it.
 *
 * <pre>{@code
 * {
 *   "name": "full",
 *   "loadtest": {"uavs": [1, 25, 50, 100, 200, 400, 700, 1000], "communications": [false, true],
 *                "repetitions": 3, "lengthM": 3000, "speedMps": 10, "altitudeM": 5, "markM": 5,
 *                "packetsPerS": 5, "packetBytes": 705},
 *   "beyond": {"uavs": [1500, 2000], "lengthM": 600},
 *   "sitl": {"uavs": [1, 5, 10, 20, 30], "lengthM": 600, "speedup": 1},
 *   "soak": {"uavs": 1000, "minutes": 30, "communications": true}
 * }
 * }</pre>
 */
public record StudyPlan(String name, LoadTest loadtest, LoadTest beyond, Sitl sitl, Soak soak) {
    /** The load-test part: every UAV on one straight overlapped path. */
    public record LoadTest(List<Integer> uavs, List<Boolean> communications, int repetitions, double lengthM,
            double speedMps, double altitudeM, double markM, double packetsPerS, int packetBytes, double speedup) {
    }

    /** SITL UAVs flying the same straight mission (each its own SITL process): readiness, CPU, RSS, slow-down. */
    public record Sitl(List<Integer> uavs, double lengthM, double speedup) {
    }

    /** A long run of many UAVs ({@code minutes} of simulated flight), the process sampled every second. */
    public record Soak(int uavs, double minutes, boolean communications, double speedup) {
    }

    private static final Set<String> TOP = Set.of("name", "loadtest", "beyond", "sitl", "soak");
    private static final Set<String> LOADTEST = Set.of("uavs", "communications", "repetitions", "lengthM",
            "speedMps", "altitudeM", "markM", "packetsPerS", "packetBytes", "speedup");
    private static final Set<String> SITL = Set.of("uavs", "lengthM", "speedup");
    private static final Set<String> SOAK = Set.of("uavs", "minutes", "communications", "speedup");

    /** Reads a plan file; {@link IllegalArgumentException} with one line naming the file and what is wrong. */
    public static StudyPlan read(Path file) throws IOException {
        JsonElement e;
        try {
            e = JsonParser.parseString(Files.readString(file, StandardCharsets.UTF_8));
        } catch (JsonParseException ex) {
            throw new IllegalArgumentException(file + ": not JSON: " + ex.getMessage());
        }
        try {
            return parse(e, file.getFileName().toString().replaceFirst("\\.json$", ""));
        } catch (IllegalArgumentException ex) {
            throw new IllegalArgumentException(file + ": " + ex.getMessage());
        }
    }

    static StudyPlan parse(JsonElement e, String defaultName) {
        if (!e.isJsonObject()) {
            throw new IllegalArgumentException("a plan is a JSON object");
        }
        JsonObject o = e.getAsJsonObject();
        known(o, TOP, "");
        String name = o.has("name") ? o.get("name").getAsString() : defaultName;
        LoadTest lt = o.has("loadtest") ? loadTest(obj(o, "loadtest"), "loadtest") : null;
        LoadTest beyond = o.has("beyond") ? loadTest(obj(o, "beyond"), "beyond") : null;
        Sitl sitl = null;
        if (o.has("sitl")) {
            JsonObject s = obj(o, "sitl");
            known(s, SITL, "sitl.");
            sitl = new Sitl(counts(s, "sitl.uavs", 1, 200), num(s, "lengthM", "sitl.", 600, 20, 100_000),
                    num(s, "speedup", "sitl.", 1, 0.1, 10));
        }
        Soak soak = null;
        if (o.has("soak")) {
            JsonObject s = obj(o, "soak");
            known(s, SOAK, "soak.");
            soak = new Soak((int) num(s, "uavs", "soak.", 1000, 1, 5000), num(s, "minutes", "soak.", 30, 0.5, 1440),
                    !s.has("communications") || s.get("communications").getAsBoolean(),
                    num(s, "speedup", "soak.", 1, 0.1, 100));
        }
        if (lt == null && beyond == null && sitl == null && soak == null) {
            throw new IllegalArgumentException("the plan has no part: give loadtest, beyond, sitl or soak");
        }
        return new StudyPlan(name, lt, beyond, sitl, soak);
    }

    private static LoadTest loadTest(JsonObject o, String part) {
        known(o, LOADTEST, part + ".");
        List<Boolean> comms = new ArrayList<>();
        if (o.has("communications")) {
            for (JsonElement c : o.getAsJsonArray("communications")) {
                comms.add(c.getAsBoolean());
            }
        } else {
            comms.add(false);
        }
        if (comms.isEmpty()) {
            throw new IllegalArgumentException(part + ".communications must list false and/or true");
        }
        return new LoadTest(counts(o, part + ".uavs", 1, 5000), List.copyOf(comms),
                (int) num(o, "repetitions", part + ".", 1, 1, 100), num(o, "lengthM", part + ".", 3000, 20, 100_000),
                num(o, "speedMps", part + ".", 10, 0.5, 50), num(o, "altitudeM", part + ".", 5, 1, 500),
                num(o, "markM", part + ".", 5, 0.5, 1000), num(o, "packetsPerS", part + ".", 5, 0.1, 1000),
                (int) num(o, "packetBytes", part + ".", 705, 1, 1400), num(o, "speedup", part + ".", 1, 0.1, 100));
    }

    private static JsonObject obj(JsonObject o, String key) {
        if (!o.get(key).isJsonObject()) {
            throw new IllegalArgumentException(key + " must be an object");
        }
        return o.getAsJsonObject(key);
    }

    private static void known(JsonObject o, Set<String> keys, String prefix) {
        for (String k : o.keySet()) {
            if (!keys.contains(k)) {
                throw new IllegalArgumentException("unknown key " + prefix + k + " (known: " + String.join(", ",
                        keys.stream().sorted().toList()) + ")");
            }
        }
    }

    private static List<Integer> counts(JsonObject o, String what, int min, int max) {
        String key = what.substring(what.indexOf('.') + 1);
        if (!o.has(key) || !o.get(key).isJsonArray() || o.getAsJsonArray(key).isEmpty()) {
            throw new IllegalArgumentException(what + " must be a non-empty list of UAV counts");
        }
        List<Integer> out = new ArrayList<>();
        for (JsonElement c : o.getAsJsonArray(key)) {
            int n = c.getAsInt();
            if (n < min || n > max) {
                throw new IllegalArgumentException(what + " must be " + min + ".." + max + ", got " + n);
            }
            out.add(n);
        }
        return List.copyOf(out);
    }

    private static double num(JsonObject o, String key, String prefix, double dflt, double min, double max) {
        if (!o.has(key)) {
            return dflt;
        }
        double v;
        try {
            v = o.get(key).getAsDouble();
        } catch (RuntimeException e) {
            throw new IllegalArgumentException(prefix + key + " must be a number");
        }
        if (!(v >= min && v <= max)) {
            throw new IllegalArgumentException(prefix + key + " must be " + fmt(min) + ".." + fmt(max) + ", got "
                    + fmt(v));
        }
        return v;
    }

    private static String fmt(double v) {
        return v == Math.rint(v) ? String.valueOf((long) v) : String.valueOf(v);
    }
}
