package org.ardusim.plot;

import java.awt.image.BufferedImage;
import java.util.Objects;
import org.jfree.chart.JFreeChart;

/** A JFreeChart chart as a {@link Picture} (the GUI shows the same chart in a {@code ChartPanel}). */
public record ChartPicture(JFreeChart chart) implements Picture {
    public ChartPicture {
        Objects.requireNonNull(chart, "chart");
    }

    @Override
    public BufferedImage render(int widthPx, int heightPx) {
        return chart.createBufferedImage(widthPx, heightPx, BufferedImage.TYPE_INT_RGB, null);
    }
}
