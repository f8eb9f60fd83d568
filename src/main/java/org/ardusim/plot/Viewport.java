package org.ardusim.plot;

import java.awt.geom.Point2D;

/**
 * Which part of the local plane the map shows: the local point at the centre of the component and the scale in
 * pixels per metre. Screen y grows downwards, north upwards. Immutable; the zoom and pan operations return a
 * new viewport and keep the point under the cursor fixed (zoom) or move with the mouse (pan).
 *
 * @param centerEastM   local east at the component centre
 * @param centerNorthM  local north at the component centre
 * @param pixelsPerMetre scale
 */
public record Viewport(double centerEastM, double centerNorthM, double pixelsPerMetre) {
    /** Closest zoom: 20 px per metre (a UAV fills a few pixels at 0.2 m). */
    public static final double MAX_PIXELS_PER_METRE = 20;
    /** Farthest zoom: about 500 km across a 1000 px window. */
    public static final double MIN_PIXELS_PER_METRE = 0.002;

    public Viewport {
        if (!(pixelsPerMetre > 0) || !Double.isFinite(pixelsPerMetre)) {
            throw new IllegalArgumentException("pixelsPerMetre must be > 0, got " + pixelsPerMetre);
        }
    }

    /** Screen x of a local east coordinate in a component {@code width} wide. */
    public double screenX(double eastM, int width) {
        return width / 2.0 + (eastM - centerEastM) * pixelsPerMetre;
    }

    /** Screen y of a local north coordinate in a component {@code height} high. */
    public double screenY(double northM, int height) {
        return height / 2.0 - (northM - centerNorthM) * pixelsPerMetre;
    }

    /** The local point (x = east, y = north) under a screen point. */
    public Point2D.Double toLocal(double screenX, double screenY, int width, int height) {
        return new Point2D.Double(centerEastM + (screenX - width / 2.0) / pixelsPerMetre,
                centerNorthM - (screenY - height / 2.0) / pixelsPerMetre);
    }

    /** Zoomed by {@code factor} (> 1 closer) keeping the local point under the screen point where it is. */
    public Viewport zoomAround(double factor, double screenX, double screenY, int width, int height) {
        double ppm = clamp(pixelsPerMetre * factor);
        Point2D.Double p = toLocal(screenX, screenY, width, height);
        double ce = p.x - (screenX - width / 2.0) / ppm;
        double cn = p.y + (screenY - height / 2.0) / ppm;
        return new Viewport(ce, cn, ppm);
    }

    /** Moved so that content follows the mouse by ({@code dxPx}, {@code dyPx}) screen pixels. */
    public Viewport pannedBy(double dxPx, double dyPx) {
        return new Viewport(centerEastM - dxPx / pixelsPerMetre, centerNorthM + dyPx / pixelsPerMetre,
                pixelsPerMetre);
    }

    /**
     * The viewport that shows a local rectangle whole with a margin of {@code marginPx} on every side; a point or
     * tiny rectangle is shown at about 200 m across.
     */
    public static Viewport fit(double minEastM, double minNorthM, double maxEastM, double maxNorthM, int width,
            int height, int marginPx) {
        double w = Math.max(maxEastM - minEastM, 1e-9);
        double h = Math.max(maxNorthM - minNorthM, 1e-9);
        double usableW = Math.max(width - 2.0 * marginPx, 10);
        double usableH = Math.max(height - 2.0 * marginPx, 10);
        double ppm = Math.min(usableW / w, usableH / h);
        ppm = Math.min(ppm, Math.min(usableW, usableH) / 200.0);
        return new Viewport((minEastM + maxEastM) / 2, (minNorthM + maxNorthM) / 2, clamp(ppm));
    }

    private static double clamp(double ppm) {
        return Math.max(MIN_PIXELS_PER_METRE, Math.min(MAX_PIXELS_PER_METRE, ppm));
    }
}
