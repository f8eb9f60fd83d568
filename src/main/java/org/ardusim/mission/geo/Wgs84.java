package org.ardusim.mission.geo;

/** The WGS84 reference ellipsoid (NIMA TR8350.2). */
public final class Wgs84 {
    /** Semi-major axis, metres. */
    public static final double A_M = 6_378_137.0;
    /** Flattening. */
    public static final double F = 1.0 / 298.257_223_563;
    /** Semi-minor axis, metres. */
    public static final double B_M = A_M * (1 - F);
    /** First eccentricity squared. */
    public static final double E2 = F * (2 - F);

    private Wgs84() {
    }
}
