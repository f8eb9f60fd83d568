package org.ardusim.experiment.output;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.time.ZoneId;
import java.time.ZonedDateTime;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.TreeMap;
import javax.imageio.ImageIO;
import org.ardusim.experiment.collision.CollisionEvent;
import org.ardusim.experiment.config.ExperimentConfig;
import org.ardusim.mission.Mission;
import org.ardusim.mission.MissionFiles;
import org.ardusim.mission.geo.GeoPoint;
import org.ardusim.mission.geo.LocalFrame;
import org.ardusim.plot.ChartPicture;
import org.ardusim.plot.MapPainter;
import org.ardusim.plot.MapPicture;
import org.ardusim.plot.TileFolder;
import org.ardusim.plot.TileKey;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.w3c.dom.Document;

/** The pictures of a results folder and the page showing them, from results made up here (no experiment run). */
class RunPlotsTest {
    @TempDir
    Path out;

    private static final ExperimentConfig CONFIG = ExperimentConfig.defaults();

    /** UAV i circles the origin at 40 + 15·i m, 20 m up, for 60 s sampled at 5 Hz, after a 5 s climb. */
    static Map<Integer, List<PathSample>> circles(int uavs) {
        LocalFrame frame = new LocalFrame(CONFIG.home().point());
        Map<Integer, List<PathSample>> paths = new TreeMap<>();
        for (int u = 0; u < uavs; u++) {
            List<PathSample> p = new ArrayList<>();
            double r = 40 + 15 * u;
            for (int k = 0; k <= 325; k++) {
                double t = k * 0.2;
                double a = t / 60 * 2 * Math.PI + u;
                double z = Math.min(20, t * 4);
                double e = r * Math.cos(a);
                double n = r * Math.sin(a);
                GeoPoint g = frame.toGeo(e, n, z);
                p.add(new PathSample(t, g.latDeg(), g.lonDeg(), g.altM(), e, n, z, t < 5 ? 0 : r * 2 * Math.PI / 60,
                        Math.toDegrees(a) + 90, "AUTO"));
            }
            paths.put(u, p);
        }
        return paths;
    }

    static RunSummary summary(Map<Integer, List<PathSample>> paths, Map<Integer, Map<String, Long>> radio,
            List<CollisionEvent> collisions, String protocolResult) {
        List<UavResult> uavs = new ArrayList<>();
        paths.forEach((u, p) -> uavs.add(UavResult.of(u, p, 2.5)));
        return new RunSummary("mission", Outcome.COMPLETED, "protocol finished", Instant.parse("2026-12-12T21:30:05Z"),
                Instant.parse("2026-12-12T21:31:10Z"), 65, 1, uavs, RadioStatistics.ofPerUav(radio), collisions,
                protocolResult);
    }

    static Map<Integer, Map<String, Long>> radio(int uavs, boolean collided) {
        Map<Integer, Map<String, Long>> m = new TreeMap<>();
        for (int u = 0; u < uavs; u++) {
            Map<String, Long> c = new LinkedHashMap<>();
            c.put("sent", 300L + u);
            c.put("waitedCarrier", collided ? 4L + u : 0L);
            c.put("collided", collided ? (long) u : 0L);
            c.put("delivered", 290L * (uavs - 1));
            c.put("inFlight", 0L);
            m.put(u, c);
        }
        return m;
    }

    private ResultsWriter writer() throws IOException {
        return new ResultsWriter(ResultsFolder.create(out, "mission",
                ZonedDateTime.of(2026, 12, 12, 21, 30, 5, 0, ZoneId.of("UTC"))));
    }

    private static void protocolFiles(Path dir, int uavs) throws IOException {
        StringBuilder lag = new StringBuilder("uav,mark_m,lag_s\n");
        StringBuilder formation = new StringBuilder("uav,time_s,error_m,master_moving\n");
        for (int u = 0; u < uavs; u++) {
            for (int m = 0; m <= 10; m++) {
                lag.append(u).append(',').append(m * 10.0).append(',').append(0.01 * u + 0.002 * m).append('\n');
                formation.append(u).append(',').append(m * 2.0).append(',').append(3.0 - 0.2 * m + u).append(",1\n");
            }
        }
        Files.writeString(dir.resolve("lag.csv"), lag);
        Files.writeString(dir.resolve("formation.csv"), formation);
        StringBuilder sep = new StringBuilder("time_s,separation_m,uav_a,uav_b\n");
        for (int k = 0; k < 300; k++) {
            sep.append(k * 0.1).append(',').append(60 - Math.abs(k - 150) * 0.3).append(",0,1\n");
        }
        Files.writeString(dir.resolve("separation.csv"), sep);
        Files.writeString(dir.resolve("mbcap.csv"), "time_s,uav,from,to,other\n8.40,0,NORMAL,STAND_STILL,1\n"
                + "8.40,1,NORMAL,STAND_STILL,0\n12.00,1,STAND_STILL,OVERTAKING,0\n20.5,1,OVERTAKING,NORMAL,0\n");
    }

    @Test
    void aRunWithPathsRadioAndEveryProtocolFileGetsEveryPictureAndAPageNamingThem() throws Exception {
        Map<Integer, List<PathSample>> paths = circles(3);
        List<Mission> missions = MissionFiles.load(Path.of("missions/three-uavs.kml"));
        RunSummary s = summary(paths, radio(3, true), List.of(new CollisionEvent(30, 0, 1, 45, 10, 20, 3, 0.5)),
                "3 of 3 UAVs <done> & \"quoted\" — 'ok' \u0001 bell");
        ResultsWriter w = writer();
        w.writeConfig(CONFIG);
        w.writePaths(paths, 1);
        protocolFiles(w.dir(), 3);
        w.writeSummary(s);
        List<DrawnPlot> drawn = w.writePlots(RunPlots.Inputs.of(s, CONFIG, missions, paths, w.dir(), Optional.empty()),
                line -> { });
        w.writeReportHtml(s, drawn);
        Path folder = w.finish();

        assertThat(drawn).allMatch(DrawnPlot::written);
        assertThat(ResultsChecks.plotFiles(folder)).containsExactly("altitude.png", "formation_error.png", "lag.png",
                "map.png", "mbcap_separation.png", "radio_frames.png", "radio_losses.png", "speed.png");
        for (String f : ResultsChecks.plotFiles(folder)) {
            ResultsChecks.assertPicture(folder.resolve(RunPlots.FOLDER).resolve(f));
        }
        Document page = ResultsChecks.parseXhtml(folder.resolve(ResultsWriter.REPORT_HTML));
        List<String> images = ResultsChecks.attributes(page, "img", "src");
        assertThat(images).as("the page shows every picture, in the report's order").containsExactly(
                "plots/map.png", "plots/altitude.png", "plots/speed.png", "plots/radio_frames.png",
                "plots/radio_losses.png", "plots/lag.png", "plots/formation_error.png", "plots/mbcap_separation.png");
        for (String target : ResultsChecks.assertOnlyLocalLinks(page)) {
            assertThat(folder.resolve(target)).as("link " + target).exists();
        }
        String text = page.getDocumentElement().getTextContent();
        assertThat(text).contains("3 of 3 UAVs <done> & \"quoted\" — 'ok' \uFFFD bell")
                .contains("Outcome: COMPLETED — protocol finished").contains("path_2.csv");
        assertThat(ResultsChecks.attributes(page, "a", "href")).contains("path_0.csv", "path_2.csv", "summary.json",
                "report.txt", "config.json", "paths.kml", "lag.csv", "mbcap.csv");
    }

    @Test
    void aRunWithoutRadioTrafficOrProtocolFilesHasOnlyTheMapAltitudeAndSpeed() throws Exception {
        Map<Integer, List<PathSample>> paths = circles(2);
        Map<Integer, Map<String, Long>> zeros = new TreeMap<>();
        zeros.put(0, Map.of("sent", 0L, "delivered", 0L));
        zeros.put(1, Map.of("sent", 0L, "delivered", 0L));
        RunSummary s = summary(paths, zeros, List.of(), "");
        List<RunPlots.Plot> plots = RunPlots.of(RunPlots.Inputs.of(s, CONFIG, List.of(), paths, out,
                Optional.empty()));
        assertThat(plots).extracting(RunPlots.Plot::name).containsExactly("map", "altitude", "speed");
    }

    @Test
    void theLossesChartHasOnlyCountersThatAreNotZeroSomewhere() throws Exception {
        Map<Integer, List<PathSample>> paths = circles(2);
        Map<Integer, Map<String, Long>> radio = radio(2, false);
        radio.get(1).put("waitedCarrier", 3L);
        RunSummary s = summary(paths, radio, List.of(), "");
        RunPlots.Plot losses = RunPlots.of(RunPlots.Inputs.of(s, CONFIG, List.of(), paths, out, Optional.empty()))
                .stream().filter(p -> p.name().equals("radio_losses")).findFirst().orElseThrow();
        var chart = ((ChartPicture) losses.draw().get()).chart();
        List<?> rows = chart.getCategoryPlot().getDataset().getRowKeys();
        List<?> columns = chart.getCategoryPlot().getDataset().getColumnKeys();
        assertThat(rows.toArray()).containsExactly("waited for the carrier (CS)");
        assertThat(columns.toArray()).containsExactly("UAV 0", "UAV 1");
    }

    @Test
    void beyondFortyUavsTheTimeChartsAreOneAggregateAndTheRadioALinePerCounter() throws Exception {
        Map<Integer, List<PathSample>> paths = circles(60);
        RunSummary s = summary(paths, radio(60, true), List.of(), "");
        Map<String, RunPlots.Plot> plots = new LinkedHashMap<>();
        RunPlots.of(RunPlots.Inputs.of(s, CONFIG, List.of(), paths, out, Optional.empty()))
                .forEach(p -> plots.put(p.name(), p));
        var altitude = ((ChartPicture) plots.get("altitude").draw().get()).chart().getXYPlot();
        assertThat(altitude.getDataset().getSeriesCount()).as("the mean with its range").isEqualTo(1);
        assertThat(altitude.getDataset().getItemCount(0)).isLessThanOrEqualTo(org.ardusim.plot.Charts.BINS);
        var interval = (org.jfree.data.xy.YIntervalSeriesCollection) altitude.getDataset();
        int last = interval.getItemCount(0) - 1;
        assertThat(interval.getYValue(0, last)).as("every UAV at 20 m at the end").isCloseTo(20, org.assertj.core
                .api.Assertions.within(1e-9));
        var frames = ((ChartPicture) plots.get("radio_frames").draw().get()).chart().getXYPlot();
        assertThat(frames.getDataset().getSeriesCount()).isEqualTo(2);
        assertThat(frames.getDataset().getItemCount(0)).isEqualTo(60);
    }

    @Test
    void theMapDrawsCachedTilesOnlyWhenEveryTileIsOnDiskAndNeverFetchesOne() throws Exception {
        Map<Integer, List<PathSample>> paths = circles(1);
        RunSummary s = summary(paths, Map.of(), List.of(), "");
        Path cache = Files.createDirectories(out.resolve("tiles"));
        TileFolder folder = new TileFolder(cache, "test tiles");
        RunPlots.Inputs in = RunPlots.Inputs.of(s, CONFIG, List.of(), paths, out, Optional.of(folder));
        MapPicture map = (MapPicture) RunPlots.of(in).get(0).draw().get();
        int w = RunPlots.MAP_WIDTH_PX;
        int h = RunPlots.MAP_HEIGHT_PX;
        MapPainter p = new MapPainter(map.viewport(w, h), w, h, true);
        List<TileKey> keys = p.visibleTiles(new LocalFrame(CONFIG.home().point()));
        assertThat(keys).isNotEmpty();
        BufferedImage magenta = new BufferedImage(256, 256, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = magenta.createGraphics();
        g.setColor(Color.MAGENTA);
        g.fillRect(0, 0, 256, 256);
        g.dispose();
        for (TileKey k : keys.subList(1, keys.size())) {
            Files.createDirectories(folder.file(k).getParent());
            ImageIO.write(magenta, "png", folder.file(k).toFile());
        }
        assertThat(map.usesTiles(w, h)).as("one tile missing: the grid").isFalse();
        assertThat(new Color(map.render(w, h).getRGB(w / 2, 2)).getGreen()).as("the grid's light background")
                .isGreaterThan(200);

        ImageIO.write(magenta, "png", folder.file(keys.get(0)).toFile());
        assertThat(map.usesTiles(w, h)).isTrue();
        // the washed tile (25 % white over magenta) shows where nothing else is drawn: the top edge's middle
        Color c = new Color(map.render(w, h).getRGB(w / 2, 2));
        assertThat(new int[] {c.getRed(), c.getGreen(), c.getBlue()}).satisfies(rgb -> {
            assertThat(rgb[0]).isEqualTo(255);
            assertThat(rgb[1]).isBetween(60, 68);
            assertThat(rgb[2]).isEqualTo(255);
        });
    }
}
