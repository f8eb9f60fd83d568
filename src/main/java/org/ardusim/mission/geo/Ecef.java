package org.ardusim.mission.geo;

/**
 * Earth-centred, Earth-fixed Cartesian coordinates in metres, and the exact conversions to and from WGS84
 * geodetic coordinates.
 */
public record Ecef(double xM, double yM, double zM) {

    /** Exact geodetic → ECEF. */
    public static Ecef fromGeo(GeoPoint p) {
        double lat = Math.toRadians(p.latDeg());
        double lon = Math.toRadians(p.lonDeg());
        double sinLat = Math.sin(lat);
        double cosLat = Math.cos(lat);
        double n = Wgs84.A_M / Math.sqrt(1 - Wgs84.E2 * sinLat * sinLat);
        double r = (n + p.altM()) * cosLat;
        return new Ecef(r * Math.cos(lon), r * Math.sin(lon), (n * (1 - Wgs84.E2) + p.altM()) * sinLat);
    }

    /**
     * ECEF → geodetic by fixed-point iteration on the latitude (converges to below 1e-12 rad within a few
     * steps anywhere near the Earth's surface); the height uses a form that stays stable at the poles.
     */
    public GeoPoint toGeo() {
        double p = Math.hypot(xM, yM);
        double lon = Math.atan2(yM, xM);
        double lat = Math.atan2(zM, p * (1 - Wgs84.E2));
        for (int i = 0; i < 20; i++) {
            double sinLat = Math.sin(lat);
            double n = Wgs84.A_M / Math.sqrt(1 - Wgs84.E2 * sinLat * sinLat);
            double next = Math.atan2(zM + Wgs84.E2 * n * sinLat, p);
            if (Math.abs(next - lat) < 1e-14) {
                lat = next;
                break;
            }
            lat = next;
        }
        double sinLat = Math.sin(lat);
        double h = p * Math.cos(lat) + zM * sinLat - Wgs84.A_M * Math.sqrt(1 - Wgs84.E2 * sinLat * sinLat);
        return new GeoPoint(Math.toDegrees(lat), Math.toDegrees(lon), h);
    }
}
