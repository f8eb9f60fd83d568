package org.ardusim.plot;

/** One slippy-map tile: zoom level and column/row (x east, y south, from the north-west corner). */
public record TileKey(int z, int x, int y) {

    public TileKey {
        if (z < 0 || z > 22) {
            throw new IllegalArgumentException("zoom must be 0..22, got " + z);
        }
        int n = 1 << z;
        if (x < 0 || x >= n || y < 0 || y >= n) {
            throw new IllegalArgumentException("tile " + x + "/" + y + " outside zoom " + z);
        }
    }

    /** Longitude of a tile column's west edge (x may be n for the east edge of the last one). */
    public static double lonDeg(int x, int z) {
        return x / (double) (1 << z) * 360.0 - 180.0;
    }

    /** Latitude of a tile row's north edge (y may be n for the south edge of the last one). */
    public static double latDeg(int y, int z) {
        double n = Math.PI - 2.0 * Math.PI * y / (1 << z);
        return Math.toDegrees(Math.atan(Math.sinh(n)));
    }

    /** The (fractional) tile column of a longitude. */
    public static double tileX(double lonDeg, int z) {
        return (lonDeg + 180.0) / 360.0 * (1 << z);
    }

    /** The (fractional) tile row of a latitude (Web Mercator, clamped to its ±85.05°). */
    public static double tileY(double latDeg, int z) {
        double lat = Math.toRadians(Math.max(-85.0511, Math.min(85.0511, latDeg)));
        return (1 - Math.log(Math.tan(lat) + 1 / Math.cos(lat)) / Math.PI) / 2 * (1 << z);
    }
}
