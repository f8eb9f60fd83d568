package org.ardusim.mission.geo;

/**
 * A local East-North-Up Cartesian frame tangent to the WGS84 ellipsoid at an origin (the experiment's home).
 * Conversions go through ECEF and are exact (no flat-Earth approximation): the only error is floating point,
 * well below a millimetre at 20 km. "Up" is height above the tangent plane, so a point at constant altitude
 * 20 km away is about 31 m "down" — use {@link GeoPoint#altM()} for altitudes and this frame for x/y.
 * Immutable and thread-safe.
 */
public final class LocalFrame {
    private final GeoPoint origin;
    private final Ecef originEcef;
    private final double sinLat;
    private final double cosLat;
    private final double sinLon;
    private final double cosLon;

    public LocalFrame(GeoPoint origin) {
        this.origin = origin;
        this.originEcef = Ecef.fromGeo(origin);
        double lat = Math.toRadians(origin.latDeg());
        double lon = Math.toRadians(origin.lonDeg());
        sinLat = Math.sin(lat);
        cosLat = Math.cos(lat);
        sinLon = Math.sin(lon);
        cosLon = Math.cos(lon);
    }

    public GeoPoint origin() {
        return origin;
    }

    /** Geodetic → local ENU metres. */
    public EnuPoint toEnu(GeoPoint p) {
        Ecef e = Ecef.fromGeo(p);
        double dx = e.xM() - originEcef.xM();
        double dy = e.yM() - originEcef.yM();
        double dz = e.zM() - originEcef.zM();
        double east = -sinLon * dx + cosLon * dy;
        double north = -sinLat * cosLon * dx - sinLat * sinLon * dy + cosLat * dz;
        double up = cosLat * cosLon * dx + cosLat * sinLon * dy + sinLat * dz;
        return new EnuPoint(east, north, up);
    }

    /** Local ENU metres → geodetic. */
    public GeoPoint toGeo(EnuPoint p) {
        return toGeo(p.eastM(), p.northM(), p.upM());
    }

    /** Local ENU metres → geodetic. */
    public GeoPoint toGeo(double eastM, double northM, double upM) {
        double dx = -sinLon * eastM - sinLat * cosLon * northM + cosLat * cosLon * upM;
        double dy = cosLon * eastM - sinLat * sinLon * northM + cosLat * sinLon * upM;
        double dz = cosLat * northM + sinLat * upM;
        return new Ecef(originEcef.xM() + dx, originEcef.yM() + dy, originEcef.zM() + dz).toGeo();
    }

    @Override
    public String toString() {
        return "LocalFrame[origin " + origin + "]";
    }
}
