package org.ardusim.protocol;

/**
 * Where a UAV stands on the ground before the experiment (its vehicle's home), for protocols without missions.
 *
 * @param latDeg     latitude, WGS84 degrees
 * @param lonDeg     longitude, degrees east
 * @param headingDeg heading on the ground, degrees clockwise from north
 */
public record StartPosition(double latDeg, double lonDeg, double headingDeg) {
    public StartPosition {
        if (!(latDeg >= -90 && latDeg <= 90) || !(lonDeg >= -180 && lonDeg <= 180) || !Double.isFinite(headingDeg)) {
            throw new IllegalArgumentException("start position out of range: " + latDeg + ", " + lonDeg + ", "
                    + headingDeg);
        }
    }

    /** {@code count} positions on a line eastward from the origin, {@code spacingM} apart, all facing north. */
    public static java.util.List<StartPosition> lineEast(double originLatDeg, double originLonDeg, int count,
            double spacingM) {
        double metresPerDegLon = 111_320.0 * Math.cos(Math.toRadians(originLatDeg));
        java.util.List<StartPosition> out = new java.util.ArrayList<>(count);
        for (int i = 0; i < count; i++) {
            out.add(new StartPosition(originLatDeg, originLonDeg + i * spacingM / metresPerDegLon, 0));
        }
        return java.util.List.copyOf(out);
    }
}
