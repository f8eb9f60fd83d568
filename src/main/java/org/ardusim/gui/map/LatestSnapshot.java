package org.ardusim.gui.map;

import java.util.Objects;
import java.util.concurrent.atomic.AtomicReference;
import org.ardusim.mission.geo.GeoPoint;

/**
 * A {@link MapSource} that any thread publishes whole snapshots into and the event thread reads the newest of
 * (a volatile reference: publishing is safe publication, reading never blocks).
 */
public final class LatestSnapshot implements MapSource {
    private final AtomicReference<MapSnapshot> latest;

    public LatestSnapshot(MapSnapshot initial) {
        latest = new AtomicReference<>(Objects.requireNonNull(initial, "initial"));
    }

    /** An empty snapshot around an origin. */
    public static LatestSnapshot around(GeoPoint origin) {
        return new LatestSnapshot(MapSnapshot.empty(origin));
    }

    /** Makes {@code snapshot} the latest; any thread. */
    public void publish(MapSnapshot snapshot) {
        latest.set(Objects.requireNonNull(snapshot, "snapshot"));
    }

    @Override
    public MapSnapshot latest() {
        return latest.get();
    }
}
