package org.ardusim.protocol;

/**
 * Optional drawing of a protocol on the GUI's map (for example predicted paths or formation slots). The GUI calls
 * {@link #draw} on its own thread at its refresh rate, with a canvas in geographic coordinates; implementations
 * read the protocol's state without blocking and never call back into the protocol's UAVs. Headless runs never
 * call it.
 */
@FunctionalInterface
public interface MapDrawing {

    /** Draws the protocol's current state. */
    void draw(MapCanvas canvas);

    /** What a protocol can draw: shapes in WGS84 degrees, colours as 0xRRGGBB. */
    interface MapCanvas {
        void line(double lat1Deg, double lon1Deg, double lat2Deg, double lon2Deg, int rgb, float widthPx);

        void circle(double latDeg, double lonDeg, double radiusM, int rgb);

        void text(double latDeg, double lonDeg, String text, int rgb);
    }
}
