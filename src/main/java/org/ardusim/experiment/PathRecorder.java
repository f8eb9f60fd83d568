package org.ardusim.experiment;

import java.util.List;
import java.util.Map;
import org.ardusim.copter.Telemetry;
import org.ardusim.experiment.output.PathSample;
import org.ardusim.experiment.output.PathStore;

/**
 * Samples every UAV's telemetry snapshot into {@link PathSample}s (the rows of {@code path_<id>.csv}) and remembers
 * the first and last battery percentage. Called only from the runner's supervisor thread. The samples go to a
 * {@link PathStore} (on disk but for the last few per UAV), so a long run's memory does not grow with its paths.
 */
final class PathRecorder {
    private final PathStore store;
    private final int[] firstBattery;
    private final int[] lastBattery;
    private final double originAltM;

    /** A recorder into {@code store} (one path per UAV of the store). */
    PathRecorder(PathStore store, double originAltM) {
        this.store = store;
        int uavCount = store.uavs();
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
        store.add(uav, new PathSample(timeS, t.latitudeDeg(), t.longitudeDeg(), t.altitudeAmslM(),
                t.localEastM(), t.localNorthM(), t.altitudeAmslM() - originAltM, t.groundSpeedMps(),
                t.headingDeg(), t.mode() == null ? "" : t.mode().name()));
        if (t.batteryPercent() >= 0) {
            if (firstBattery[uav] < 0) {
                firstBattery[uav] = t.batteryPercent();
            }
            lastBattery[uav] = t.batteryPercent();
        }
    }

    /** Every UAV's samples so far, by UAV id, read from the store one UAV at a time (nothing is copied here). */
    Map<Integer, List<PathSample>> paths() {
        return store.view();
    }

    /** Battery used by UAV {@code uav} in percent points, NaN when unknown. */
    synchronized double batteryUsedPercent(int uav) {
        return firstBattery[uav] < 0 ? Double.NaN : firstBattery[uav] - lastBattery[uav];
    }
}
