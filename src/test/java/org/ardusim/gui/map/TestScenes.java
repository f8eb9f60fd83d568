package org.ardusim.gui.map;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.ardusim.mission.MissionFiles;
import org.ardusim.mission.geo.GeoPoint;
import org.ardusim.mission.geo.LocalFrame;

/** Map contents for tests, screenshots and the benchmark: UAVs part-way along their planned missions. */
public final class TestScenes {
    public static final GeoPoint HOME = new GeoPoint(39.482, -0.346, 0);

    private TestScenes() {
    }

    /** The ten sample missions of missions/ten, each UAV a different fraction along its own. */
    public static MapSnapshot tenUavsFlying(Path missionsTen) throws Exception {
        LocalFrame frame = new LocalFrame(HOME);
        List<PlannedPath> planned = PlannedPath.of(MissionFiles.load(missionsTen), frame);
        List<UavSnapshot> uavs = new ArrayList<>();
        Map<Integer, PathTrack> flown = new HashMap<>();
        for (PlannedPath p : planned) {
            double fraction = 0.25 + 0.06 * p.uavId();
            PathRecorder rec = new PathRecorder(0.5);
            double[] last = along(p.path(), fraction, rec, p.uavId());
            flown.put(p.uavId(), rec.track());
            GeoPoint g = frame.toGeo(last[0], last[1], 0);
            uavs.add(new UavSnapshot(p.uavId(), g.latDeg(), g.lonDeg(), last[0], last[1], 20 + 3 * p.uavId(),
                    8 + p.uavId() * 0.3, last[2], "AUTO", 95 - 2.5 * p.uavId(), "flying",
                    false));
        }
        return new MapSnapshot(1, HOME, uavs, planned, flown, new MapSnapshot.Wind(5.5, 250), 2.5, List.of());
    }

    /** {@code n} UAVs each with a wiggly path of {@code points} points, spread over a few kilometres. */
    public static MapSnapshot manyUavs(int n, int points) {
        List<UavSnapshot> uavs = new ArrayList<>();
        Map<Integer, PathTrack> flown = new HashMap<>();
        java.util.Random r = new java.util.Random(1);
        for (int i = 0; i < n; i++) {
            double e = (i % 25) * 120.0 - 1500;
            double nn = (i / 25) * 120.0 - 1200;
            PathRecorder rec = new PathRecorder(0);
            double heading = r.nextDouble() * 2 * Math.PI;
            for (int k = 0; k < points; k++) {
                heading += (r.nextDouble() - 0.5) * 0.2;
                e += Math.sin(heading) * 0.8;
                nn += Math.cos(heading) * 0.8;
                rec.add(e, nn);
            }
            uavs.add(new UavSnapshot(i, 39.48, -0.34, e, nn, 30, 10, Math.toDegrees(heading), "AUTO", 80, "",
                    i % 97 == 0));
            flown.put(i, rec.track());
        }
        return new MapSnapshot(1, HOME, uavs, List.of(), flown, new MapSnapshot.Wind(3, 90), 2.5, List.of());
    }

    /** Walks {@code fraction} of a path's length, recording points every metre with a small drift. */
    private static double[] along(PathTrack path, double fraction, PathRecorder rec, int seed) {
        double total = 0;
        for (int i = 1; i < path.size(); i++) {
            total += Math.hypot(path.eastM(i) - path.eastM(i - 1), path.northM(i) - path.northM(i - 1));
        }
        double todo = total * fraction;
        double e = path.eastM(0);
        double n = path.northM(0);
        double heading = 0;
        for (int i = 1; i < path.size() && todo > 0; i++) {
            double de = path.eastM(i) - path.eastM(i - 1);
            double dn = path.northM(i) - path.northM(i - 1);
            double len = Math.hypot(de, dn);
            heading = Math.toDegrees(Math.atan2(de, dn));
            double step = Math.min(len, todo);
            for (double s = 0; s <= step; s += 1) {
                double drift = Math.sin((s + seed * 13) / 9.0) * 1.2;
                e = path.eastM(i - 1) + de * s / len + dn / len * drift;
                n = path.northM(i - 1) + dn * s / len - de / len * drift;
                rec.add(e, n);
            }
            todo -= step;
        }
        double h = ((heading % 360) + 360) % 360;
        return new double[] {e, n, h >= 359.95 ? 0 : h};
    }
}
