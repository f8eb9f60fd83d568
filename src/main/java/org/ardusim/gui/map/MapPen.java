package org.ardusim.gui.map;

/**
 * What a protocol draws with on the map, in local metres east/north of the experiment origin. Deliberately free
 * of AWT and Swing types (colours are {@code 0xAARRGGBB} ints, widths are screen pixels) so that the protocol
 * SPI can expose it to protocol code, which must stay portable to a UAV without a display; the map turns the
 * calls into Java2D at the current zoom and rendering quality.
 */
public interface MapPen {

    /** A straight line. */
    void line(double east1M, double north1M, double east2M, double north2M, int argb, float widthPx, boolean dashed);

    /** A polyline through {@code count} points. */
    void polyline(double[] eastM, double[] northM, int count, int argb, float widthPx, boolean dashed);

    /** A circle of a radius in metres (scales with zoom), outlined or filled. */
    void circle(double eastM, double northM, double radiusM, int argb, boolean filled);

    /** A dot of a fixed screen size (does not scale with zoom). */
    void dot(double eastM, double northM, float diameterPx, int argb);

    /** A text label, left-aligned just right of the point. */
    void text(double eastM, double northM, String text, int argb);

    /** Metres per screen pixel at the current zoom, to decide how much detail is worth drawing. */
    double metresPerPixel();
}
