package org.ardusim.experiment.output;

import java.util.List;
import java.util.Map;

/**
 * The frame of the mobility traces: ns-2 and BonnMotion want coordinates and times ≥ 0, so the traces use the
 * local metres of the samples shifted by offsets, the same for every UAV: {@code x' = x + offsetXM} (east),
 * {@code y' = y + offsetYM} (north), {@code z' = z + offsetZM} (up), {@code t' = t + offsetTimeS}. An offset is
 * the smallest shift making every value ≥ 0 (0 when they already are). The extents are the largest shifted
 * values.
 */
public record MobilityFrame(double offsetXM, double offsetYM, double offsetZM, double offsetTimeS, double maxXM,
        double maxYM, double maxZM, double maxTimeS, int nodes) {

    /** The frame of a set of paths (UAVs without samples are left out of the traces and of {@code nodes}). */
    public static MobilityFrame of(Map<Integer, List<PathSample>> paths) {
        double minX = 0;
        double minY = 0;
        double minZ = 0;
        double minT = 0;
        double maxX = Double.NEGATIVE_INFINITY;
        double maxY = Double.NEGATIVE_INFINITY;
        double maxZ = Double.NEGATIVE_INFINITY;
        double maxT = Double.NEGATIVE_INFINITY;
        int nodes = 0;
        for (List<PathSample> path : paths.values()) {
            if (path.isEmpty()) {
                continue;
            }
            nodes++;
            for (PathSample s : path) {
                minX = Math.min(minX, s.xM());
                minY = Math.min(minY, s.yM());
                minZ = Math.min(minZ, s.zM());
                minT = Math.min(minT, s.timeS());
                maxX = Math.max(maxX, s.xM());
                maxY = Math.max(maxY, s.yM());
                maxZ = Math.max(maxZ, s.zM());
                maxT = Math.max(maxT, s.timeS());
            }
        }
        if (nodes == 0) {
            return new MobilityFrame(0, 0, 0, 0, 0, 0, 0, 0, 0);
        }
        return new MobilityFrame(shift(minX), shift(minY), shift(minZ), shift(minT), maxX - minX, maxY - minY,
                maxZ - minZ, maxT - minT, nodes);
    }

    private static double shift(double min) {
        return min < 0 ? -min : 0.0; // never -0.0
    }

    double x(PathSample s) {
        return s.xM() + offsetXM;
    }

    double y(PathSample s) {
        return s.yM() + offsetYM;
    }

    double z(PathSample s) {
        return s.zM() + offsetZM;
    }

    double t(PathSample s) {
        return s.timeS() + offsetTimeS;
    }

    /** One comment line describing the shift, for the trace headers. */
    String describe() {
        return String.format(java.util.Locale.ROOT,
                "x = east + %.3f m, y = north + %.3f m, z = up + %.3f m, t = experiment time + %.3f s", offsetXM,
                offsetYM, offsetZM, offsetTimeS);
    }
}
