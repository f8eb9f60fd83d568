package org.ardusim.gui.map;

import org.ardusim.protocol.MapDrawing;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.TreeMap;
import org.ardusim.mission.geo.GeoPoint;

/**
 * The ready-made adapter between a live experiment and the GUI: one writer thread (the runner's sampler)
 * reports each UAV's state with {@link #update(UavSnapshot)}, which also records its flown path, and calls
 * {@link #publish()} after each round (e.g. at 10 Hz); the map and the table read {@link #latest()} on the
 * event thread. Publishing builds one immutable {@link MapSnapshot} without copying paths.
 *
 * <p>Threads: {@code update}, {@code setDrawings}, {@code setWind} and {@code publish} from one writer thread
 * only; {@code latest} from any thread.
 */
public final class LiveMapModel implements MapSource {
    /** Points of a flown path closer than this to the previous one are not recorded. */
    public static final double PATH_STEP_M = 0.5;

    private final LatestSnapshot published;
    private final GeoPoint origin;
    private final List<PlannedPath> planned;
    private final double collisionRadiusM;
    private final Map<Integer, UavSnapshot> uavs = new TreeMap<>();
    private final Map<Integer, PathRecorder> paths = new HashMap<>();
    private MapSnapshot.Wind wind;
    private List<MapDrawing> drawings = List.of();
    private long version;

    /**
     * @param origin           the experiment origin (local 0, 0)
     * @param planned          the planned missions
     * @param wind             the configured wind
     * @param collisionRadiusM radius of the circles drawn around UAVs (half the detector's distance), 0 for none
     */
    public LiveMapModel(GeoPoint origin, List<PlannedPath> planned, MapSnapshot.Wind wind, double collisionRadiusM) {
        this.origin = Objects.requireNonNull(origin, "origin");
        this.planned = List.copyOf(planned);
        this.wind = Objects.requireNonNull(wind, "wind");
        this.collisionRadiusM = collisionRadiusM;
        this.published = new LatestSnapshot(MapSnapshot.ofPlanned(0, origin, this.planned));
    }

    /** The latest state of one UAV; its position is appended to its flown path when it is airborne. */
    public void update(UavSnapshot uav) {
        uavs.put(uav.id(), uav);
        if (uav.altM() > 0.3) {
            paths.computeIfAbsent(uav.id(), id -> new PathRecorder(PATH_STEP_M)).add(uav.eastM(), uav.northM());
        }
    }

    /** The protocol drawings shown from the next publication on. */
    public void setDrawings(List<MapDrawing> newDrawings) {
        drawings = List.copyOf(newDrawings);
    }

    public void setWind(MapSnapshot.Wind newWind) {
        wind = Objects.requireNonNull(newWind, "wind");
    }

    /** Publishes everything reported so far as one snapshot. */
    public MapSnapshot publish() {
        Map<Integer, PathTrack> flown = new HashMap<>();
        for (var e : paths.entrySet()) {
            flown.put(e.getKey(), e.getValue().track());
        }
        MapSnapshot s = new MapSnapshot(++version, origin, new ArrayList<>(uavs.values()), planned, flown, wind,
                collisionRadiusM, drawings);
        published.publish(s);
        return s;
    }

    @Override
    public MapSnapshot latest() {
        return published.latest();
    }
}
