package org.ardusim.experiment.output;

import java.io.BufferedWriter;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

/**
 * paths.kml: the flown paths for Google Earth, one Placemark {@code UAV <id>} per UAV with a coloured LineString.
 * Altitudes are {@code relativeToGround}: the sample's z (metres above the experiment origin), like missions.kml.
 */
public final class PathsKml {
    /** Line colours, KML aabbggrr, cycled over the UAVs. */
    private static final String[] COLOURS = {"ff0000ff", "ff00ff00", "ffff0000", "ff00ffff", "ffff00ff",
        "ffffff00", "ff0080ff", "ff8000ff", "ff80ff00", "ffff8000"};

    private PathsKml() {
    }

    public static void write(Path file, Map<Integer, List<PathSample>> paths) throws IOException {
        try (BufferedWriter w = Files.newBufferedWriter(file, StandardCharsets.UTF_8)) {
            w.write("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
            w.write("<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n  <Document>\n    <name>ArduSim paths</name>\n");
            for (int i = 0; i < COLOURS.length; i++) {
                w.write("    <Style id=\"uav" + i + "\"><LineStyle><color>" + COLOURS[i]
                        + "</color><width>3</width></LineStyle></Style>\n");
            }
            for (var e : paths.entrySet()) {
                if (e.getValue().isEmpty()) {
                    continue;
                }
                w.write("    <Placemark>\n      <name>UAV " + e.getKey() + "</name>\n");
                w.write("      <styleUrl>#uav" + Math.floorMod(e.getKey(), COLOURS.length) + "</styleUrl>\n");
                w.write("      <LineString>\n        <altitudeMode>relativeToGround</altitudeMode>\n");
                w.write("        <coordinates>\n");
                StringBuilder line = new StringBuilder(48);
                for (PathSample s : e.getValue()) {
                    line.setLength(0);
                    Decimal.append(line.append("          "), s.lonDeg(), 7).append(',');
                    Decimal.append(line, s.latDeg(), 7).append(',');
                    Decimal.append(line, s.zM(), 2).append('\n');
                    w.append(line);
                }
                w.write("        </coordinates>\n      </LineString>\n    </Placemark>\n");
            }
            w.write("  </Document>\n</kml>\n");
        }
    }
}
