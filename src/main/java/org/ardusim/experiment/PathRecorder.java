package org.ardusim.experiment;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.ardusim.copter.Telemetry;
import org.ardusim.experiment.output.PathSample;

/**
 * Samples every UAV's telemetry snapshot into {@link PathSample}s (the rows of {@code path_<id>.csv}) and remembers
 * the first and last battery percentage. Called only from the runner's supervisor thread; {@link #paths()} copies.
 */
final class PathRecorder {
    private final List<List<PathSample>> paths = new ArrayList<>();
    private final int[] firstBattery;
    private final int[] lastBattery;
    private final double originAltM;

    PathRecorder(int uavCount, double originAltM) {
        for (int i = 0; i < uavCount; i++) {
            paths.add(new ArrayList<>());
        }
        firstBattery = new int[uavCount];
        lastBattery = new int[uavCount];
        java.util.Arrays.fill(firstBattery, -1);
        java.util.Arrays.fill(lastBattery, -1);
        this.originAltM = originAltM;
    }

    /** One sample of UAV {@code uav} at experiment time {@code timeS}; nothing when it has no position yet. */
    synchronized void sample(int uav, double timeS, Telemetry t) {
        if (!t.hasPosition() || !Double.isFinite(t.latitudeDeg())) {
            return;
        }
        paths.get(uav).add(new PathSample(timeS, t.latitudeDeg(), t.longitudeDeg(), t.altitudeAmslM(),
                t.localEastM(), t.localNorthM(), t.altitudeAmslM() - originAltM, t.groundSpeedMps(),
                t.headingDeg(), t.mode() == null ? "" : t.mode().name()));
        if (t.batteryPercent() >= 0) {
            if (firstBattery[uav] < 0) {
                firstBattery[uav] = t.batteryPercent();
            }
            lastBattery[uav] = t.batteryPercent();
        }
    }

    /** Every UAV's samples so far, by UAV id. */
    synchronized Map<Integer, List<PathSample>> paths() {
        Map<Integer, List<PathSample>> m = new TreeMap<>();
        for (int i = 0; i < paths.size(); i++) {
            m.put(i, List.copyOf(paths.get(i)));
        }
        return m;
    }

    /** Battery used by UAV {@code uav} in percent points, NaN when unknown. */
    synchronized double batteryUsedPercent(int uav) {
        return firstBattery[uav] < 0 ? Double.NaN : firstBattery[uav] - lastBattery[uav];
    }
}
