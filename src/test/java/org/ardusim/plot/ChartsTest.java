package org.ardusim.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.awt.Color;
import java.util.Collection;
import java.util.List;
import org.jfree.chart.plot.Marker;
import org.jfree.chart.ui.Layer;
import org.jfree.chart.ui.RectangleAnchor;
import org.jfree.chart.ui.TextAnchor;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class ChartsTest {

    /**
     * A line in the left half of the axis labels to its right (the study's channel capacity at 190 UAVs was cut by
     * the plot's left edge), one in the right half to its left.
     */
    @ParameterizedTest
    @CsvSource({"190, true", "900, false"})
    void aVerticalMarkLabelsOnTheSideOfItsLineWithRoom(double x, boolean toItsRight) {
        ChartPicture chart = Charts.lines("t", "UAVs", "%",
                List.of(new Charts.Line("l", Color.BLUE, new Points().add(0, 1).add(1000, 2))));
        Charts.markX(chart, x, "mark", Color.DARK_GRAY);
        Collection<?> markers = chart.chart().getXYPlot().getDomainMarkers(Layer.FOREGROUND);
        assertEquals(1, markers.size());
        Marker m = (Marker) markers.iterator().next();
        assertEquals(toItsRight ? RectangleAnchor.TOP_RIGHT : RectangleAnchor.TOP_LEFT, m.getLabelAnchor());
        assertEquals(toItsRight ? TextAnchor.TOP_LEFT : TextAnchor.TOP_RIGHT, m.getLabelTextAnchor());
    }
}
