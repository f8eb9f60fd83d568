package org.ardusim.protocol.followme;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.ardusim.mission.geo.GeoPoint;

/**
 * A recorded flight to replay: a CSV with a header naming a latitude column ({@code lat}, {@code lat_deg},
 * {@code latitude}...) and a longitude column ({@code lon}, {@code lng}, {@code longitude}...) — the per-UAV path
 * CSV of a results folder is one. Points closer than {@code minStepM} to the previous kept one are skipped.
 */
final class RouteCsv {
    private RouteCsv() {
    }

    static List<GeoPoint> read(Path file, double minStepM) throws IOException {
        List<String> lines = Files.readAllLines(file);
        if (lines.isEmpty()) {
            throw new IOException(file + " is empty");
        }
        String[] header = lines.get(0).toLowerCase(Locale.ROOT).split(",");
        int lat = -1;
        int lon = -1;
        for (int i = 0; i < header.length; i++) {
            String h = header[i].trim();
            if (lat < 0 && h.startsWith("lat")) {
                lat = i;
            } else if (lon < 0 && (h.startsWith("lon") || h.startsWith("lng"))) {
                lon = i;
            }
        }
        if (lat < 0 || lon < 0) {
            throw new IOException(file + ": line 1: expected a header with latitude and longitude columns");
        }
        List<GeoPoint> out = new ArrayList<>();
        for (int n = 1; n < lines.size(); n++) {
            String l = lines.get(n).trim();
            if (l.isEmpty()) {
                continue;
            }
            String[] f = l.split(",");
            GeoPoint p;
            try {
                p = GeoPoint.of(Double.parseDouble(f[lat]), Double.parseDouble(f[lon]));
            } catch (RuntimeException e) {
                throw new IOException(file + ": line " + (n + 1) + ": expected numbers in columns " + (lat + 1)
                        + " and " + (lon + 1));
            }
            if (out.isEmpty() || out.get(out.size() - 1).horizontalDistanceM(p) >= minStepM) {
                out.add(p);
            }
        }
        if (out.isEmpty()) {
            throw new IOException(file + ": no points");
        }
        return List.copyOf(out);
    }
}
