package org.ardusim.mission.geo;

import org.ardusim.mission.geo.UtmCoordinate.Hemisphere;

/**
 * WGS84 ↔ UTM by the Krüger series of the transverse Mercator projection, carried to sixth order in the third
 * flattening n (the formulation of Karney, "Transverse Mercator with an accuracy of a few nanometers", 2011).
 * Accurate to well below a millimetre within a zone and a few degrees beyond it. Zones follow the standard
 * rule plus the Norway (32V) and Svalbard (31X–37X) exceptions; latitudes from 80° S to 84° N.
 */
public final class Utm {
    private static final double K0 = 0.9996;
    private static final double FALSE_EASTING_M = 500_000;
    private static final double FALSE_NORTHING_SOUTH_M = 10_000_000;
    private static final double N = Wgs84.F / (2 - Wgs84.F);
    private static final double E = Math.sqrt(Wgs84.E2);
    private static final double RECTIFYING_RADIUS_M;
    private static final double[] ALPHA = new double[7];
    private static final double[] BETA = new double[7];

    static {
        double n = N;
        double n2 = n * n;
        double n3 = n2 * n;
        double n4 = n3 * n;
        double n5 = n4 * n;
        double n6 = n5 * n;
        RECTIFYING_RADIUS_M = Wgs84.A_M / (1 + n) * (1 + n2 / 4 + n4 / 64 + n6 / 256);
        ALPHA[1] = n / 2 - 2 * n2 / 3 + 5 * n3 / 16 + 41 * n4 / 180 - 127 * n5 / 288 + 7891 * n6 / 37800;
        ALPHA[2] = 13 * n2 / 48 - 3 * n3 / 5 + 557 * n4 / 1440 + 281 * n5 / 630 - 1983433 * n6 / 1935360;
        ALPHA[3] = 61 * n3 / 240 - 103 * n4 / 140 + 15061 * n5 / 26880 + 167603 * n6 / 181440;
        ALPHA[4] = 49561 * n4 / 161280 - 179 * n5 / 168 + 6601661 * n6 / 7257600;
        ALPHA[5] = 34729 * n5 / 80640 - 3418889 * n6 / 1995840;
        ALPHA[6] = 212378941 * n6 / 319334400;
        BETA[1] = n / 2 - 2 * n2 / 3 + 37 * n3 / 96 - n4 / 360 - 81 * n5 / 512 + 96199 * n6 / 604800;
        BETA[2] = n2 / 48 + n3 / 15 - 437 * n4 / 1440 + 46 * n5 / 105 - 1118711 * n6 / 3870720;
        BETA[3] = 17 * n3 / 480 - 37 * n4 / 840 - 209 * n5 / 4480 + 5569 * n6 / 90720;
        BETA[4] = 4397 * n4 / 161280 - 11 * n5 / 504 - 830251 * n6 / 7257600;
        BETA[5] = 4583 * n5 / 161280 - 108847 * n6 / 3991680;
        BETA[6] = 20648693 * n6 / 638668800;
    }

    private Utm() {
    }

    /** The standard UTM zone of a position, with the Norway and Svalbard exceptions. */
    public static int zoneOf(double latDeg, double lonDeg) {
        checkLatitude(latDeg);
        double lon = lonDeg >= 180 ? lonDeg - 360 : lonDeg;
        int zone = (int) Math.floor((lon + 180) / 6) + 1;
        zone = Math.min(Math.max(zone, 1), 60);
        if (latDeg >= 56 && latDeg < 64 && lon >= 3 && lon < 12) {
            return 32;
        }
        if (latDeg >= 72 && lon >= 0 && lon < 42) {
            if (lon < 9) {
                return 31;
            } else if (lon < 21) {
                return 33;
            } else if (lon < 33) {
                return 35;
            }
            return 37;
        }
        return zone;
    }

    /** Longitude of the central meridian of a zone, degrees. */
    public static double centralMeridianDeg(int zone) {
        if (zone < 1 || zone > 60) {
            throw new IllegalArgumentException("UTM zone must be 1..60, got " + zone);
        }
        return zone * 6.0 - 183.0;
    }

    /** Geodetic → UTM in the position's own zone and hemisphere. */
    public static UtmCoordinate fromGeo(double latDeg, double lonDeg) {
        return fromGeo(latDeg, lonDeg, zoneOf(latDeg, lonDeg), latDeg >= 0 ? Hemisphere.NORTH : Hemisphere.SOUTH);
    }

    /** Geodetic → UTM in the position's own zone and hemisphere. */
    public static UtmCoordinate fromGeo(GeoPoint p) {
        return fromGeo(p.latDeg(), p.lonDeg());
    }

    /**
     * Geodetic → UTM in a forced zone and hemisphere (to keep a whole experiment in one grid even when it
     * straddles a zone boundary).
     */
    public static UtmCoordinate fromGeo(double latDeg, double lonDeg, int zone, Hemisphere hemisphere) {
        checkLatitude(latDeg);
        double dLon = lonDeg - centralMeridianDeg(zone);
        dLon = dLon - 360 * Math.floor((dLon + 180) / 360);
        if (Math.abs(dLon) > 30) {
            throw new IllegalArgumentException("longitude " + lonDeg + " is too far from UTM zone " + zone);
        }
        double phi = Math.toRadians(latDeg);
        double lambda = Math.toRadians(dLon);
        double tau = Math.tan(phi);
        double sigma = Math.sinh(E * atanh(E * tau / Math.sqrt(1 + tau * tau)));
        double tauPrime = tau * Math.sqrt(1 + sigma * sigma) - sigma * Math.sqrt(1 + tau * tau);
        double xiPrime = Math.atan2(tauPrime, Math.cos(lambda));
        double etaPrime = asinh(Math.sin(lambda) / Math.sqrt(tauPrime * tauPrime + Math.cos(lambda) * Math.cos(lambda)));
        double xi = xiPrime;
        double eta = etaPrime;
        for (int j = 1; j <= 6; j++) {
            xi += ALPHA[j] * Math.sin(2 * j * xiPrime) * Math.cosh(2 * j * etaPrime);
            eta += ALPHA[j] * Math.cos(2 * j * xiPrime) * Math.sinh(2 * j * etaPrime);
        }
        double easting = FALSE_EASTING_M + K0 * RECTIFYING_RADIUS_M * eta;
        double northing = K0 * RECTIFYING_RADIUS_M * xi;
        if (hemisphere == Hemisphere.SOUTH) {
            northing += FALSE_NORTHING_SOUTH_M;
        }
        return new UtmCoordinate(zone, hemisphere, easting, northing);
    }

    /** UTM → geodetic (altitude 0). */
    public static GeoPoint toGeo(UtmCoordinate c) {
        double northing = c.northingM() - (c.hemisphere() == Hemisphere.SOUTH ? FALSE_NORTHING_SOUTH_M : 0);
        double xi = northing / (K0 * RECTIFYING_RADIUS_M);
        double eta = (c.eastingM() - FALSE_EASTING_M) / (K0 * RECTIFYING_RADIUS_M);
        double xiPrime = xi;
        double etaPrime = eta;
        for (int j = 1; j <= 6; j++) {
            xiPrime -= BETA[j] * Math.sin(2 * j * xi) * Math.cosh(2 * j * eta);
            etaPrime -= BETA[j] * Math.cos(2 * j * xi) * Math.sinh(2 * j * eta);
        }
        double sinhEta = Math.sinh(etaPrime);
        double cosXi = Math.cos(xiPrime);
        double tauPrime = Math.sin(xiPrime) / Math.hypot(sinhEta, cosXi);
        double lambda = Math.atan2(sinhEta, cosXi);
        double tau = tauPrime;
        double oneMinusE2 = 1 - Wgs84.E2;
        for (int i = 0; i < 10; i++) {
            double sigma = Math.sinh(E * atanh(E * tau / Math.sqrt(1 + tau * tau)));
            double tauI = tau * Math.sqrt(1 + sigma * sigma) - sigma * Math.sqrt(1 + tau * tau);
            double delta = (tauPrime - tauI) / Math.sqrt(1 + tauI * tauI)
                    * (1 + oneMinusE2 * tau * tau) / (oneMinusE2 * Math.sqrt(1 + tau * tau));
            tau += delta;
            if (Math.abs(delta) < 1e-14 * Math.max(1, Math.abs(tau))) {
                break;
            }
        }
        double latDeg = Math.toDegrees(Math.atan(tau));
        double lonDeg = centralMeridianDeg(c.zone()) + Math.toDegrees(lambda);
        lonDeg = lonDeg - 360 * Math.floor((lonDeg + 180) / 360);
        return new GeoPoint(latDeg, lonDeg, 0);
    }

    private static void checkLatitude(double latDeg) {
        if (!(latDeg >= -80 && latDeg <= 84)) {
            throw new IllegalArgumentException("UTM covers latitudes 80 S to 84 N, got " + latDeg);
        }
    }

    private static double atanh(double x) {
        return 0.5 * Math.log1p(2 * x / (1 - x));
    }

    private static double asinh(double x) {
        double ax = Math.abs(x);
        return Math.copySign(Math.log1p(ax + ax * ax / (1 + Math.sqrt(1 + ax * ax))), x);
    }
}
