package org.ardusim.plot;

import java.util.List;
import java.util.Objects;
import org.ardusim.mission.geo.EnuPoint;
import org.ardusim.mission.geo.GeoPoint;
import org.ardusim.mission.geo.LocalFrame;

/**
 * One UAV's path in the local plane for the map picture: metres east and north of the experiment origin.
 *
 * @param uavId  whose path (its colour)
 * @param eastM  east coordinates
 * @param northM north coordinates, as many
 */
public record Track(int uavId, double[] eastM, double[] northM) {
    public Track {
        Objects.requireNonNull(eastM, "eastM");
        Objects.requireNonNull(northM, "northM");
        if (eastM.length != northM.length) {
            throw new IllegalArgumentException("east and north differ in length");
        }
    }

    /** The track through geographic points, in the local frame {@code frame}. */
    public static Track of(int uavId, List<GeoPoint> points, LocalFrame frame) {
        double[] e = new double[points.size()];
        double[] n = new double[points.size()];
        for (int i = 0; i < points.size(); i++) {
            EnuPoint p = frame.toEnu(points.get(i));
            e[i] = p.eastM();
            n[i] = p.northM();
        }
        return new Track(uavId, e, n);
    }

    public int size() {
        return eastM.length;
    }
}
