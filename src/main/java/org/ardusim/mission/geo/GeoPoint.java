package org.ardusim.mission.geo;

import java.util.Locale;

/**
 * A WGS84 position: latitude and longitude in degrees, altitude in metres. What the altitude is relative to
 * (ellipsoid, mean sea level, home) is up to the user; conversions treat it as height above the ellipsoid.
 */
public record GeoPoint(double latDeg, double lonDeg, double altM) {

    public GeoPoint {
        if (!(latDeg >= -90 && latDeg <= 90)) {
            throw new IllegalArgumentException("latitude must be in [-90, 90] degrees, got " + latDeg);
        }
        if (!(lonDeg >= -180 && lonDeg <= 180)) {
            throw new IllegalArgumentException("longitude must be in [-180, 180] degrees, got " + lonDeg);
        }
        if (!Double.isFinite(altM)) {
            throw new IllegalArgumentException("altitude must be finite, got " + altM);
        }
    }

    /** A point at altitude 0. */
    public static GeoPoint of(double latDeg, double lonDeg) {
        return new GeoPoint(latDeg, lonDeg, 0);
    }

    public GeoPoint withAltM(double newAltM) {
        return new GeoPoint(latDeg, lonDeg, newAltM);
    }

    /** Horizontal (East-North) distance to another point, metres; exact to millimetres up to tens of km. */
    public double horizontalDistanceM(GeoPoint other) {
        EnuPoint enu = new LocalFrame(withAltM(0)).toEnu(other.withAltM(0));
        return Math.hypot(enu.eastM(), enu.northM());
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "%.7f,%.7f %.2f m", latDeg, lonDeg, altM);
    }
}
