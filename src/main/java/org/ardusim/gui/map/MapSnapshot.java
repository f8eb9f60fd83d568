package org.ardusim.gui.map;

import org.ardusim.protocol.MapDrawing;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import org.ardusim.mission.geo.GeoPoint;

/**
 * Everything the map draws at one instant, immutable and published whole (from a {@link MapSource}). Local
 * coordinates are metres east/north of {@link #origin()}, the experiment's home.
 *
 * @param version          grows with every publication; the map repaints only when it changes
 * @param origin           the experiment origin (local 0,0), also used to place map tiles
 * @param uavs             the UAVs, in id order
 * @param planned          planned missions (dashed)
 * @param flown            flown paths by UAV id (thick, in the UAV's colour)
 * @param wind             the wind, or {@link Wind#CALM}
 * @param collisionRadiusM radius of the collision circles drawn around every UAV, or 0 for none (detector off)
 * @param drawings         protocol drawings, painted above the paths and below the UAV icons
 */
public record MapSnapshot(long version, GeoPoint origin, List<UavSnapshot> uavs, List<PlannedPath> planned,
        Map<Integer, PathTrack> flown, Wind wind, double collisionRadiusM, List<MapDrawing> drawings) {

    /** Wind as the map shows it: speed and the direction it blows from (clockwise from north). */
    public record Wind(double speedMps, double fromDeg) {
        public static final Wind CALM = new Wind(0, 0);
    }

    public MapSnapshot {
        Objects.requireNonNull(origin, "origin");
        uavs = List.copyOf(uavs);
        planned = List.copyOf(planned);
        flown = Map.copyOf(flown);
        Objects.requireNonNull(wind, "wind");
        drawings = List.copyOf(drawings);
    }

    /** The same contents under another version number. */
    public MapSnapshot withVersion(long newVersion) {
        return new MapSnapshot(newVersion, origin, uavs, planned, flown, wind, collisionRadiusM, drawings);
    }

    /** Nothing to draw yet, around an origin. */
    public static MapSnapshot empty(GeoPoint origin) {
        return new MapSnapshot(0, origin, List.of(), List.of(), Map.of(), Wind.CALM, 0, List.of());
    }

    /** Only planned missions (the configuration dialog's preview). */
    public static MapSnapshot ofPlanned(long version, GeoPoint origin, List<PlannedPath> planned) {
        return new MapSnapshot(version, origin, List.of(), planned, Map.of(), Wind.CALM, 0, List.of());
    }
}
