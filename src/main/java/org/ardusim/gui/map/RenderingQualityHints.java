package org.ardusim.gui.map;

import java.awt.Graphics2D;
import java.awt.RenderingHints;
import org.ardusim.experiment.config.RenderingQuality;

/**
 * The Java2D hints of the paper's rendering quality levels (its section 4.1.1), applied to a graphics context
 * before the map paints:
 * <ul>
 *   <li>RQ1 maximum performance: no antialiasing, speed-first rendering, strokes snapped to pixels;</li>
 *   <li>RQ2: text antialiased;</li>
 *   <li>RQ3: text and lines antialiased, strokes at sub-pixel accuracy ({@code STROKE_PURE});</li>
 *   <li>RQ4: RQ3 plus quality-first rendering, alpha interpolation, colour rendering and bilinear tile scaling.</li>
 * </ul>
 */
public final class RenderingQualityHints {
    private RenderingQualityHints() {
    }

    /** Sets the hints of {@code quality} on {@code g} (every hint the levels touch, so levels can be switched). */
    public static void apply(Graphics2D g, RenderingQuality quality) {
        boolean text = quality.compareTo(RenderingQuality.RQ2) >= 0;
        boolean lines = quality.compareTo(RenderingQuality.RQ3) >= 0;
        boolean best = quality == RenderingQuality.RQ4;
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING,
                text ? RenderingHints.VALUE_TEXT_ANTIALIAS_ON : RenderingHints.VALUE_TEXT_ANTIALIAS_OFF);
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING,
                lines ? RenderingHints.VALUE_ANTIALIAS_ON : RenderingHints.VALUE_ANTIALIAS_OFF);
        g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL,
                lines ? RenderingHints.VALUE_STROKE_PURE : RenderingHints.VALUE_STROKE_NORMALIZE);
        g.setRenderingHint(RenderingHints.KEY_RENDERING,
                best ? RenderingHints.VALUE_RENDER_QUALITY
                        : quality == RenderingQuality.RQ1 ? RenderingHints.VALUE_RENDER_SPEED
                        : RenderingHints.VALUE_RENDER_DEFAULT);
        g.setRenderingHint(RenderingHints.KEY_ALPHA_INTERPOLATION,
                best ? RenderingHints.VALUE_ALPHA_INTERPOLATION_QUALITY
                        : RenderingHints.VALUE_ALPHA_INTERPOLATION_SPEED);
        g.setRenderingHint(RenderingHints.KEY_COLOR_RENDERING,
                best ? RenderingHints.VALUE_COLOR_RENDER_QUALITY : RenderingHints.VALUE_COLOR_RENDER_SPEED);
        g.setRenderingHint(RenderingHints.KEY_INTERPOLATION,
                best ? RenderingHints.VALUE_INTERPOLATION_BILINEAR
                        : RenderingHints.VALUE_INTERPOLATION_NEAREST_NEIGHBOR);
        g.setRenderingHint(RenderingHints.KEY_FRACTIONALMETRICS,
                best ? RenderingHints.VALUE_FRACTIONALMETRICS_ON : RenderingHints.VALUE_FRACTIONALMETRICS_OFF);
    }
}
