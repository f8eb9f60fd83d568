package org.ardusim.experiment.output;

import java.io.BufferedWriter;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * mobility.ns2: the paths as an ns-2 movement file (the {@code setdest} format ns-2, ns-3's Ns2MobilityHelper and
 * BonnMotion's exporter use). Comment lines start with {@code #}; then per UAV its initial position
 * ({@code $node_(i) set X_ x}, {@code Y_}, {@code Z_ 0.0}: ns-2 nodes are 2-D), then per pair of consecutive samples
 * that moves, {@code $ns_ at t "$node_(i) setdest x y speed"}: at the first sample's time, head for the second
 * sample's position at the speed that gets there at its time. Node {@code i} is the UAV id. Coordinates and times
 * are shifted as {@link MobilityFrame} says.
 */
public final class Ns2Mobility {
    private static final double STILL_M = 1e-3;

    private Ns2Mobility() {
    }

    public static void write(Path file, Map<Integer, List<PathSample>> paths, MobilityFrame frame)
            throws IOException {
        try (BufferedWriter w = Files.newBufferedWriter(file, StandardCharsets.UTF_8)) {
            w.write("# ArduSim mobility trace, ns-2 setdest format, " + frame.nodes() + " nodes (node i = UAV i)\n");
            w.write("# " + frame.describe() + "\n");
            for (var e : paths.entrySet()) {
                if (e.getValue().isEmpty()) {
                    continue;
                }
                int id = e.getKey();
                PathSample first = e.getValue().get(0);
                w.write(String.format(Locale.ROOT, "$node_(%d) set X_ %.3f%n", id, frame.x(first)));
                w.write(String.format(Locale.ROOT, "$node_(%d) set Y_ %.3f%n", id, frame.y(first)));
                w.write(String.format(Locale.ROOT, "$node_(%d) set Z_ 0.000%n", id));
            }
            StringBuilder line = new StringBuilder(80);
            for (var e : paths.entrySet()) {
                int id = e.getKey();
                List<PathSample> path = e.getValue();
                for (int i = 1; i < path.size(); i++) {
                    PathSample a = path.get(i - 1);
                    PathSample b = path.get(i);
                    double dt = b.timeS() - a.timeS();
                    double d = Math.hypot(b.xM() - a.xM(), b.yM() - a.yM());
                    if (dt <= 0 || d < STILL_M) {
                        continue;
                    }
                    line.setLength(0);
                    Decimal.append(line.append("$ns_ at "), frame.t(a), 3).append(" \"$node_(").append(id)
                            .append(") setdest ");
                    Decimal.append(line, frame.x(b), 3).append(' ');
                    Decimal.append(line, frame.y(b), 3).append(' ');
                    Decimal.append(line, d / dt, 3).append("\"\n");
                    w.append(line);
                }
            }
        }
    }
}
