package org.ardusim.experiment.output;

import java.awt.GraphicsEnvironment;
import java.nio.file.Path;
import java.time.ZoneId;
import java.time.ZonedDateTime;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.ardusim.experiment.config.ExperimentConfig;

/**
 * A child JVM for {@link HeadlessPlotsTest}: writes the pictures of a made-up three-UAV run into a results folder
 * under {@code args[0]}, then prints {@code headless=<GraphicsEnvironment.isHeadless()>} and the folder.
 */
public final class HeadlessPlotsMain {
    private HeadlessPlotsMain() {
    }

    public static void main(String[] args) throws Exception {
        Map<Integer, List<PathSample>> paths = RunPlotsTest.circles(3);
        RunSummary s = RunPlotsTest.summary(paths, RunPlotsTest.radio(3, true), List.of(), "");
        ResultsWriter w = new ResultsWriter(ResultsFolder.create(Path.of(args[0]), "headless",
                ZonedDateTime.of(2026, 12, 12, 21, 30, 5, 0, ZoneId.of("UTC"))));
        List<DrawnPlot> drawn = w.writePlots(RunPlots.Inputs.of(s, ExperimentConfig.defaults(), List.of(), paths,
                w.dir(), Optional.empty()), System.out::println);
        w.writeReportHtml(s, drawn);
        Path folder = w.finish();
        System.out.println("headless=" + GraphicsEnvironment.isHeadless());
        System.out.println("folder=" + folder);
    }
}
