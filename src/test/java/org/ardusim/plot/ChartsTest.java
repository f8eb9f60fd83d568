package org.ardusim.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.awt.Color;
import java.util.Collection;
import java.util.List;
import org.jfree.chart.plot.Marker;
import org.jfree.chart.ui.Layer;
import org.jfree.chart.ui.RectangleAnchor;
import org.jfree.chart.ui.TextAnchor;
import org.junit.jupiter.api.Test;

class ChartsTest {

    private static ChartPicture zeroToThousand() {
        Points p = new Points().add(0, 1).add(1000, 2);
        return Charts.lines("t", "UAVs", "%", List.of(new Charts.Line("l", Color.BLUE, p)));
    }

    private static Marker onlyMarker(ChartPicture chart) {
        Collection<?> markers = chart.chart().getXYPlot().getDomainMarkers(Layer.FOREGROUND);
        assertEquals(1, markers.size());
        return (Marker) markers.iterator().next();
    }

    @Test
    void aLineInTheLeftHalfLabelsToItsRightSoTheLabelIsNotCutByThePlotsLeftEdge() {
        ChartPicture chart = zeroToThousand();
        Charts.markX(chart, 190, "channel capacity", Color.DARK_GRAY);
        Marker m = onlyMarker(chart);
        assertEquals(RectangleAnchor.TOP_RIGHT, m.getLabelAnchor());
        assertEquals(TextAnchor.TOP_LEFT, m.getLabelTextAnchor());
    }

    @Test
    void aLineInTheRightHalfLabelsToItsLeft() {
        ChartPicture chart = zeroToThousand();
        Charts.markX(chart, 900, "landed", Color.DARK_GRAY);
        Marker m = onlyMarker(chart);
        assertEquals(RectangleAnchor.TOP_LEFT, m.getLabelAnchor());
        assertEquals(TextAnchor.TOP_RIGHT, m.getLabelTextAnchor());
    }
}
