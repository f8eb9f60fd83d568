package org.ardusim.copter;

/**
 * The one seam for geodesy in the copter package: local metres around an origin, distances, UTM. Until
 * org.ardusim.mission provides WGS84 geodesy this uses a local tangent plane on the WGS84 ellipsoid
 * (accurate to centimetres over the few kilometres of an experiment) and reports UTM as unknown.
 */
final class Geo {
    private static final double A = 6378137.0;
    private static final double F = 1 / 298.257223563;
    private static final double E2 = F * (2 - F);

    private Geo() {
    }

    /** East and north metres of (lat, lon) from the origin, into {@code out[0..1]}. */
    static void toLocal(double originLatDeg, double originLonDeg, double latDeg, double lonDeg, double[] out) {
        double phi = Math.toRadians(originLatDeg);
        double s = Math.sin(phi);
        double w = Math.sqrt(1 - E2 * s * s);
        double rn = A / w;                       // prime vertical radius
        double rm = A * (1 - E2) / (w * w * w);  // meridian radius
        out[0] = Math.toRadians(lonDeg - originLonDeg) * rn * Math.cos(phi);
        out[1] = Math.toRadians(latDeg - originLatDeg) * rm;
    }

    /** Horizontal distance in metres between two nearby points. */
    static double distanceM(double lat1, double lon1, double lat2, double lon2) {
        double[] d = new double[2];
        toLocal(lat1, lon1, lat2, lon2, d);
        return Math.hypot(d[0], d[1]);
    }

    /** UTM easting, northing, zone into {@code out}; NaN/0 while the geodesy package is not there. */
    static void toUtm(double latDeg, double lonDeg, double[] out) {
        out[0] = Double.NaN;
        out[1] = Double.NaN;
        out[2] = 0;
    }
}
