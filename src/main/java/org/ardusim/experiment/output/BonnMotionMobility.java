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
 * mobility.bonnmotion and mobility.params: the paths in BonnMotion's native 3-D format, which OMNeT++/INET's
 * {@code BonnMotionMobility} reads with {@code is3D = true}: one line per node, the node's samples as
 * {@code t x y z} quadruples separated by spaces ("at time t the node is at x, y, z"), no header. Line k is the
 * k-th UAV in id order that has samples (line k = UAV k when ids are 0..n-1 and every UAV has a path).
 * Coordinates and times are shifted as {@link MobilityFrame} says.
 *
 * <p>The params file holds the scenario parameters BonnMotion's tools expect beside a {@code .movements.gz}
 * ({@code model}, {@code ignore}, {@code randomSeed}, {@code x}, {@code y}, {@code z}, {@code duration}, {@code nn},
 * {@code J=3D}) plus the offsets used; to use BonnMotion's converters, gzip mobility.bonnmotion as
 * {@code mobility.movements.gz} beside it.
 */
public final class BonnMotionMobility {
    private BonnMotionMobility() {
    }

    public static void write(Path movements, Path params, Map<Integer, List<PathSample>> paths,
            MobilityFrame frame, long seed) throws IOException {
        try (BufferedWriter w = Files.newBufferedWriter(movements, StandardCharsets.UTF_8)) {
            for (List<PathSample> path : paths.values()) {
                if (path.isEmpty()) {
                    continue;
                }
                StringBuilder line = new StringBuilder();
                for (PathSample s : path) {
                    if (line.length() > 0) {
                        line.append(' ');
                    }
                    Decimal.append(line, frame.t(s), 3).append(' ');
                    Decimal.append(line, frame.x(s), 3).append(' ');
                    Decimal.append(line, frame.y(s), 3).append(' ');
                    Decimal.append(line, frame.z(s), 3);
                }
                w.append(line);
                w.write('\n');
            }
        }
        String p = String.format(Locale.ROOT, "model=ArduSim%nignore=0.0%nrandomSeed=%d%nx=%.3f%ny=%.3f%nz=%.3f%n"
                + "duration=%.3f%nnn=%d%nJ=3D%noffsetX=%.3f%noffsetY=%.3f%noffsetZ=%.3f%noffsetTime=%.3f%n",
                seed, frame.maxXM(), frame.maxYM(), frame.maxZM(), frame.maxTimeS(), frame.nodes(), frame.offsetXM(),
                frame.offsetYM(), frame.offsetZM(), frame.offsetTimeS());
        Files.writeString(params, p, StandardCharsets.UTF_8);
    }
}
