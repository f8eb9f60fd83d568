package org.ardusim.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Component;
import java.awt.Container;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Optional;
import javax.swing.JTabbedPane;
import org.ardusim.experiment.RunResult;
import org.ardusim.experiment.output.Outcome;
import org.jfree.chart.ChartPanel;
import org.jfree.chart.plot.XYPlot;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;

@ExtendWith(RequiresDisplay.class)
class ResultsDialogTest {
    private static final Duration WAIT = Duration.ofSeconds(20);

    @TempDir
    Path dir;

    @AfterEach
    void close() {
        Edt.disposeAll();
    }

    private static ChartPanel chartIn(Container c) {
        for (Component k : c.getComponents()) {
            if (k instanceof ChartPanel p) {
                return p;
            }
            if (k instanceof Container inner) {
                ChartPanel p = chartIn(inner);
                if (p != null) {
                    return p;
                }
            }
        }
        return null;
    }

    @Test
    void aLoadTestsLagFileGetsAPlotWithALinePerUav() throws Exception {
        Files.writeString(dir.resolve("lag.csv"), "uav,mark_m,lag_s\n0,5.0,0.01\n0,10.0,0.02\n1,5.0,-0.01\n"
                + "1,10.0,0.03\n1,15.0,0.05\n");
        RunResult r = new RunResult(Outcome.COMPLETED, "protocol finished", Optional.of(dir), Optional.empty());
        ResultsDialog d = Edt.call(() -> {
            ResultsDialog x = new ResultsDialog(null, r);
            x.setVisible(true);
            return x;
        });
        Edt.await("the plots", WAIT, d::plotsReady);
        JTabbedPane tabs = Edt.call(() -> (JTabbedPane) ConfigDialogTest.find(d, "results.tabs"));
        assertThat(Edt.call(() -> tabs.indexOfTab("Lag"))).isPositive();
        assertThat(Edt.call(() -> tabs.indexOfTab("Formation error"))).as("no formation.csv, no tab").isNegative();
        assertThat(Edt.call(() -> tabs.indexOfTab("Map"))).as("no paths, no map").isNegative();
        Container lag = Edt.call(() -> (Container) ConfigDialogTest.find(d, "results.plot.lag"));
        assertThat(Edt.call(() -> chartIn(lag))).isNotNull();
        XYPlot plot = Edt.call(() -> chartIn(lag).getChart().getXYPlot());
        assertThat(plot.getDataset().getSeriesCount()).isEqualTo(2);
        assertThat(plot.getDataset().getItemCount(1)).isEqualTo(3);
        assertThat(plot.getDataset().getYValue(1, 2)).isEqualTo(0.05);
    }
}
