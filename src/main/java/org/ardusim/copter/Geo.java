package org.ardusim.copter;

import org.ardusim.mission.geo.EnuPoint;
import org.ardusim.mission.geo.GeoPoint;
import org.ardusim.mission.geo.LocalFrame;
import org.ardusim.mission.geo.Utm;
import org.ardusim.mission.geo.UtmCoordinate;

/**
 * The one seam between the copter package and geodesy (org.ardusim.mission.geo): local east/north metres
 * around the experiment origin, horizontal distances, UTM.
 */
final class Geo {
    private final LocalFrame frame;

    Geo(double originLatDeg, double originLonDeg) {
        this.frame = new LocalFrame(new GeoPoint(originLatDeg, originLonDeg, 0));
    }

    /** East and north metres of (lat, lon) from the origin, into {@code out[0..1]}. */
    void toLocal(double latDeg, double lonDeg, double[] out) {
        EnuPoint p = frame.toEnu(new GeoPoint(latDeg, lonDeg, 0));
        out[0] = p.eastM();
        out[1] = p.northM();
    }

    /** Horizontal distance in metres between two points. */
    static double distanceM(double lat1, double lon1, double lat2, double lon2) {
        if (Double.isNaN(lat1) || Double.isNaN(lat2)) {
            return Double.POSITIVE_INFINITY;
        }
        return new GeoPoint(lat1, lon1, 0).horizontalDistanceM(new GeoPoint(lat2, lon2, 0));
    }

    /** UTM easting, northing and zone into {@code out}. */
    static void toUtm(double latDeg, double lonDeg, double[] out) {
        try {
            UtmCoordinate c = Utm.fromGeo(latDeg, lonDeg);
            out[0] = c.eastingM();
            out[1] = c.northingM();
            out[2] = c.zone();
        } catch (IllegalArgumentException e) {
            out[0] = Double.NaN;
            out[1] = Double.NaN;
            out[2] = 0;
        }
    }
}
