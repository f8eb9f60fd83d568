package org.ardusim.experiment.run;

import static org.assertj.core.api.Assertions.assertThat;

import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import javax.xml.parsers.DocumentBuilderFactory;
import org.ardusim.experiment.config.ExperimentConfig;
import org.ardusim.experiment.output.PathCsv;
import org.ardusim.experiment.output.PathSample;
import org.ardusim.experiment.output.ResultsWriter;
import org.ardusim.mission.MissionFiles;

/** Reading a results folder back, for the end-to-end tests. */
final class RunChecks {
    private RunChecks() {
    }

    static JsonObject summary(Path folder) throws IOException {
        return JsonParser.parseString(Files.readString(folder.resolve(ResultsWriter.SUMMARY), StandardCharsets.UTF_8))
                .getAsJsonObject();
    }

    /** Every results file exists and parses; returns the paths by UAV id. */
    static List<List<PathSample>> everyFileParses(Path folder, int uavs, boolean withMissions) throws Exception {
        assertThat(folder.getFileName().toString()).doesNotEndWith(".incomplete");
        ExperimentConfig.load(folder.resolve(ResultsWriter.CONFIG));
        JsonObject summary = summary(folder);
        assertThat(summary.get("uavCount").getAsInt()).isEqualTo(uavs);
        assertThat(Files.readString(folder.resolve(ResultsWriter.REPORT))).startsWith("Outcome: ");
        var xml = DocumentBuilderFactory.newInstance();
        xml.newDocumentBuilder().parse(folder.resolve(ResultsWriter.PATHS_KML).toFile());
        if (withMissions) {
            assertThat(MissionFiles.load(folder.resolve(ResultsWriter.MISSIONS_KML))).hasSize(uavs);
        }
        List<String> ns2 = Files.readAllLines(folder.resolve(ResultsWriter.NS2));
        assertThat(ns2).anyMatch(l -> l.startsWith("$ns_ at "));
        assertThat(ns2).allMatch(l -> l.isEmpty() || l.startsWith("#") || l.startsWith("$"));
        List<String> bonn = Files.readAllLines(folder.resolve(ResultsWriter.BONNMOTION));
        assertThat(bonn).hasSize(uavs);
        for (String line : bonn) {
            assertThat(line.trim().split(" +").length % 4).isZero();
        }
        assertThat(Files.readString(folder.resolve(ResultsWriter.BONNMOTION_PARAMS))).contains("nn=" + uavs);
        assertThat(folder.resolve(ResultsWriter.LOG)).exists();
        List<List<PathSample>> paths = new java.util.ArrayList<>();
        for (int i = 0; i < uavs; i++) {
            List<PathSample> p = PathCsv.read(folder.resolve(PathCsv.fileName(i)));
            assertThat(p).as("path of UAV %d", i).isNotEmpty();
            paths.add(p);
        }
        return paths;
    }

    /** Metres between two points, flat earth around the first (centimetre-exact over a few hundred metres). */
    static double distanceM(double lat1, double lon1, double lat2, double lon2) {
        double north = Math.toRadians(lat2 - lat1) * 6_371_008.8;
        double east = Math.toRadians(lon2 - lon1) * 6_371_008.8 * Math.cos(Math.toRadians(lat1));
        return Math.hypot(north, east);
    }

    /** The shortest horizontal distance from a point to the polyline of a path (segments between samples). */
    static double closestApproachM(List<PathSample> path, double lat, double lon) {
        double best = Double.MAX_VALUE;
        double k = Math.toRadians(1) * 6_371_008.8;
        double c = Math.cos(Math.toRadians(lat));
        for (int i = 0; i + 1 < path.size(); i++) {
            PathSample a = path.get(i);
            PathSample b = path.get(i + 1);
            double ax = (a.lonDeg() - lon) * k * c;
            double ay = (a.latDeg() - lat) * k;
            double bx = (b.lonDeg() - lon) * k * c;
            double by = (b.latDeg() - lat) * k;
            double dx = bx - ax;
            double dy = by - ay;
            double len2 = dx * dx + dy * dy;
            double t = len2 == 0 ? 0 : Math.max(0, Math.min(1, -(ax * dx + ay * dy) / len2));
            best = Math.min(best, Math.hypot(ax + t * dx, ay + t * dy));
        }
        return best;
    }
}
