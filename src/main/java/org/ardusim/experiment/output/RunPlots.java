package org.ardusim.experiment.output;

import java.awt.Color;
import java.io.BufferedReader;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.SortedMap;
import java.util.TreeMap;
import java.util.function.Supplier;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.ardusim.experiment.collision.CollisionEvent;
import org.ardusim.experiment.config.ConfigException;
import org.ardusim.experiment.config.ExperimentConfig;
import org.ardusim.mission.Mission;
import org.ardusim.mission.MissionFiles;
import org.ardusim.mission.MissionFormatException;
import org.ardusim.mission.geo.GeoPoint;
import org.ardusim.mission.geo.LocalFrame;
import org.ardusim.plot.ChartPicture;
import org.ardusim.plot.Charts;
import org.ardusim.plot.MapPicture;
import org.ardusim.plot.Picture;
import org.ardusim.plot.Points;
import org.ardusim.plot.TileFolder;
import org.ardusim.plot.Track;
import org.ardusim.plot.UavPalette;

/**
 * The pictures of a run — which exist and how each is drawn — for the results folder's {@code plots/} (PNG, by
 * {@link ResultsWriter}) and the GUI's results dialog alike: the map of planned and flown paths, altitude and
 * speed over time, the radio's counters per UAV, and the protocols' own files: loadtest's {@code lag.csv},
 * followme's {@code formation.csv}, mbcap's {@code separation.csv} with the state changes of {@code mbcap.csv}.
 * Deciding which pictures exist is cheap; each is drawn only when asked ({@link Plot#draw()}).
 */
public final class RunPlots {
    /** The sub-folder of a results folder holding the pictures. */
    public static final String FOLDER = "plots";
    public static final int CHART_WIDTH_PX = 1000;
    public static final int CHART_HEIGHT_PX = 560;
    public static final int MAP_WIDTH_PX = 1100;
    public static final int MAP_HEIGHT_PX = 850;
    private static final Pattern PATH_FILE = Pattern.compile("path_(\\d+)\\.csv");
    private static final String MANY = " Beyond " + Charts.MAX_LINES
            + " UAVs: the mean over all UAVs in each time interval, the range from the lowest to the highest shaded.";

    private RunPlots() {
    }

    /**
     * One picture of a run.
     *
     * @param name        the file name without {@code .png} (also the GUI's component name)
     * @param title       a short title (the GUI's tab)
     * @param description one or two sentences saying what it shows (the HTML report's caption)
     * @param widthPx     its size in the results folder
     * @param heightPx    its size in the results folder
     * @param draw        draws it (may be slow: a thousand UAVs)
     */
    public record Plot(String name, String title, String description, int widthPx, int heightPx,
            Supplier<Picture> draw) {
        /** {@code name.png}. */
        public String fileName() {
            return name + ".png";
        }

        /** Its path relative to the results folder, {@code plots/name.png}. */
        public String relativePath() {
            return FOLDER + "/" + fileName();
        }
    }

    /**
     * What a run's pictures are drawn from.
     *
     * @param summary  the run's figures (radio counters, collisions), if known
     * @param config   its configuration (origin, wind, collision distance)
     * @param flights  each UAV's thinned path, by UAV id
     * @param missions the planned missions, mission i flown by UAV i
     * @param folder   the results folder (the protocols' files are read from it)
     * @param tiles    the map-tile disk cache to read, if any
     */
    public record Inputs(Optional<RunSummary> summary, ExperimentConfig config, SortedMap<Integer, Flight> flights,
            List<Mission> missions, Path folder, Optional<TileFolder> tiles) {
        public Inputs {
            Objects.requireNonNull(summary, "summary");
            Objects.requireNonNull(config, "config");
            flights = Collections.unmodifiableSortedMap(new TreeMap<>(flights));
            missions = List.copyOf(missions);
            Objects.requireNonNull(folder, "folder");
            Objects.requireNonNull(tiles, "tiles");
        }

        /** From a run still in memory (the writer): its paths are thinned here. */
        public static Inputs of(RunSummary summary, ExperimentConfig config, List<Mission> missions,
                Map<Integer, List<PathSample>> paths, Path folder, Optional<TileFolder> tiles) {
            int keep = Flight.pointsPerUav(paths.size());
            SortedMap<Integer, Flight> flights = new TreeMap<>();
            paths.forEach((uav, p) -> flights.put(uav, Flight.of(uav, p, keep)));
            return new Inputs(Optional.of(summary), config, flights, missions, folder, tiles);
        }

        /**
         * From a results folder (the GUI's dialog): {@code config.json} (defaults when missing), {@code missions.kml}
         * (none when missing or unreadable) and every {@code path_<id>.csv}, one at a time.
         */
        public static Inputs read(Path folder, Optional<RunSummary> summary, Optional<TileFolder> tiles)
                throws IOException {
            ExperimentConfig config = ExperimentConfig.defaults();
            Path cfg = folder.resolve(ResultsWriter.CONFIG);
            if (Files.isRegularFile(cfg)) {
                try {
                    config = ExperimentConfig.load(cfg);
                } catch (ConfigException e) {
                    config = ExperimentConfig.defaults();
                }
            }
            List<Mission> missions = List.of();
            Path kml = folder.resolve(ResultsWriter.MISSIONS_KML);
            if (Files.isRegularFile(kml)) {
                try {
                    missions = MissionFiles.load(kml);
                } catch (MissionFormatException | IOException e) {
                    missions = List.of();
                }
            }
            SortedMap<Integer, Path> files = new TreeMap<>();
            try (Stream<Path> s = Files.list(folder)) {
                s.forEach(p -> {
                    Matcher m = PATH_FILE.matcher(p.getFileName().toString());
                    if (m.matches()) {
                        files.put(Integer.parseInt(m.group(1)), p);
                    }
                });
            }
            int keep = Flight.pointsPerUav(files.size());
            SortedMap<Integer, Flight> flights = new TreeMap<>();
            for (var e : files.entrySet()) {
                flights.put(e.getKey(), Flight.of(e.getKey(), PathCsv.read(e.getValue()), keep));
            }
            return new Inputs(summary, config, flights, missions, folder, tiles);
        }
    }

    /** The pictures this run has, in the order the report shows them. */
    public static List<Plot> of(Inputs in) {
        List<Plot> out = new ArrayList<>();
        boolean anyPath = in.flights().values().stream().anyMatch(f -> f.size() > 0);
        if (anyPath || !in.missions().isEmpty()) {
            out.add(new Plot("map", "Map", "Planned missions (dashed, waypoints as dots) and flown paths (thick), one"
                    + " colour per UAV, each UAV's icon where it ended and collisions as red circles, in metres from"
                    + " the experiment origin: map tiles when the tile cache holds them, otherwise the local"
                    + " east/north grid.", MAP_WIDTH_PX, MAP_HEIGHT_PX, () -> map(in)));
        }
        if (anyPath) {
            out.add(chart("altitude", "Altitude", "Each UAV's height above the experiment origin over the test (from"
                    + " its path_<id>.csv)." + MANY, () -> Charts.perUav("Altitude over time", "time (s)",
                    "height above the origin (m)", series(in, f -> f.upM()))));
        }
        if (in.flights().values().stream().anyMatch(f -> hasFinite(f.speedMps()))) {
            out.add(chart("speed", "Speed", "Each UAV's ground speed over the test, as its vehicle reported it."
                    + MANY, () -> Charts.perUav("Ground speed over time", "time (s)", "ground speed (m/s)",
                    series(in, f -> f.speedMps()))));
        }
        in.summary().ifPresent(s -> radio(s.radio(), out));
        for (CsvPlot p : CSV_PLOTS) {
            Path csv = in.folder().resolve(p.csv());
            if (hasRows(csv)) {
                out.add(chart(p.name(), p.tab(), p.description() + MANY.replace("time interval", "interval"),
                        () -> Charts.perUav(p.title(), p.xLabel(), p.yLabel(), perUav(csv, p))));
            }
        }
        Path separation = in.folder().resolve(MBCAP_SEPARATION);
        if (hasRows(separation)) {
            out.add(chart("mbcap_separation", "Separation", "MBCAP: the horizontal distance between the closest two"
                    + " flying UAVs (within its altitude difference), sampled at 10 Hz (separation.csv), with each"
                    + " state change of mbcap.csv as a dashed line, and the collision detector's distance.",
                    () -> separationChart(in, separation)));
        }
        return out;
    }

    // ---- the map -----------------------------------------------------------------------------------------------

    private static MapPicture map(Inputs in) {
        GeoPoint origin = in.config().home().point();
        LocalFrame frame = new LocalFrame(origin);
        List<Track> planned = new ArrayList<>();
        for (int i = 0; i < in.missions().size(); i++) {
            planned.add(Track.of(i, in.missions().get(i).path(), frame));
        }
        List<Track> flown = new ArrayList<>();
        List<MapPicture.Uav> uavs = new ArrayList<>();
        for (Flight f : in.flights().values()) {
            if (f.size() == 0) {
                continue;
            }
            flown.add(new Track(f.uav(), f.eastM(), f.northM()));
            int last = f.size() - 1;
            uavs.add(new MapPicture.Uav(f.uav(), f.eastM()[last], f.northM()[last], f.lastHeadingDeg(),
                    f.upM()[last]));
        }
        List<MapPicture.Collision> collisions = new ArrayList<>();
        for (CollisionEvent c : in.summary().map(RunSummary::collisions).orElse(List.of())) {
            collisions.add(new MapPicture.Collision(c.xM(), c.yM()));
        }
        var wind = in.config().wind();
        return new MapPicture(origin, planned, flown, uavs, collisions, in.config().collision().distanceM(),
                wind.speedMps(), wind.directionDeg(), in.tiles());
    }

    // ---- charts of the paths ---------------------------------------------------------------------------------

    private static Plot chart(String name, String tab, String description, Supplier<Picture> chart) {
        return new Plot(name, tab, description, CHART_WIDTH_PX, CHART_HEIGHT_PX, chart);
    }

    private static SortedMap<Integer, Points> series(Inputs in, java.util.function.Function<Flight, double[]> y) {
        SortedMap<Integer, Points> out = new TreeMap<>();
        for (Flight f : in.flights().values()) {
            double[] ys = y.apply(f);
            Points p = new Points(f.size());
            for (int i = 0; i < f.size(); i++) {
                p.add(f.timeS()[i], ys[i]);
            }
            if (!p.isEmpty()) {
                out.put(f.uav(), p);
            }
        }
        return out;
    }

    private static boolean hasFinite(double[] v) {
        for (double d : v) {
            if (Double.isFinite(d)) {
                return true;
            }
        }
        return false;
    }

    // ---- radio ---------------------------------------------------------------------------------------------

    /** Counters of the frames chart, and their legend labels. */
    static final List<String> FRAME_COUNTERS = List.of("sent", "delivered");
    private static final List<String> FRAME_LABELS = List.of("sent", "delivered (received)");
    /** Counters of the losses chart, and their legend labels: each shown when some UAV has it above 0. */
    static final List<String> LOSS_COUNTERS = List.of("collided", "waitedCarrier", "waitedOwnFrame", "lostChannel",
            "lostTransmitting", "droppedBufferFull");
    private static final List<String> LOSS_LABELS = List.of("collided", "waited for the carrier (CS)",
            "waited for its own frame", "lost to the channel model", "lost while transmitting",
            "dropped: reception buffer full");

    private static void radio(RadioStatistics radio, List<Plot> out) {
        if (radio.perUav().isEmpty()) {
            return;
        }
        List<String> frames = new ArrayList<>();
        List<String> frameLabels = new ArrayList<>();
        pick(radio, FRAME_COUNTERS, FRAME_LABELS, frames, frameLabels);
        if (!frames.isEmpty()) {
            out.add(chart("radio_frames", "Radio", "The radio frames each UAV sent and the frames delivered to it"
                    + " (received), over the whole run (summary.json's radio.perUav).", () -> Charts.countersPerUav(
                    "Radio frames per UAV", "frames", frames, frameLabels, radio.perUav())));
        }
        List<String> losses = new ArrayList<>();
        List<String> lossLabels = new ArrayList<>();
        pick(radio, LOSS_COUNTERS, LOSS_LABELS, losses, lossLabels);
        if (!losses.isEmpty()) {
            out.add(chart("radio_losses", "Radio losses", "Per UAV: frames lost to collisions (overlapping"
                    + " airtimes at the receiver), to the channel model, while transmitting and to a full reception"
                    + " buffer, and the sends that waited for the carrier (carrier sense) or for the UAV's own"
                    + " previous frame; only the counters that are not zero everywhere.", () -> Charts.countersPerUav(
                    "Radio losses and waits per UAV", "frames", losses, lossLabels, radio.perUav())));
        }
    }

    private static void pick(RadioStatistics radio, List<String> counters, List<String> labels, List<String> outC,
            List<String> outL) {
        for (int i = 0; i < counters.size(); i++) {
            Long total = radio.total().get(counters.get(i));
            if (total != null && total > 0) {
                outC.add(counters.get(i));
                outL.add(labels.get(i));
            }
        }
    }

    // ---- the protocols' files ------------------------------------------------------------------------------

    /** A protocol's CSV with a {@code uav} column, plotted as a line per UAV of column {@code y} against {@code x}. */
    record CsvPlot(String csv, String name, String tab, String title, String description, String x, String xLabel,
            String y, String yLabel) {
    }

    static final List<CsvPlot> CSV_PLOTS = List.of(
            new CsvPlot("lag.csv", "lag", "Lag", "Time lag against the reference flight (loadtest)", "loadtest: each"
                    + " UAV's lag behind the reference flight at every mark along the path (lag.csv).", "mark_m",
                    "distance along the path (m)", "lag_s", "lag (s)"),
            new CsvPlot("formation.csv", "formation_error", "Formation error", "Distance to the formation slot"
                    + " (followme)", "followme: each follower's distance to its slot in the formation over the test"
                    + " (formation.csv).", "time_s", "time (s)", "error_m", "error (m)"));

    /** mbcap's closest-pair samples. */
    static final String MBCAP_SEPARATION = "separation.csv";
    /** mbcap's state changes. */
    static final String MBCAP_STATES = "mbcap.csv";
    /** State changes drawn with a label; beyond, only their lines. */
    private static final int MAX_MARK_LABELS = 24;

    private static SortedMap<Integer, Points> perUav(Path csv, CsvPlot p) {
        SortedMap<Integer, Points> byUav = new TreeMap<>();
        try {
            CsvColumns.read(csv, List.of("uav", p.x(), p.y()), f -> {
                double uav = CsvColumns.number(f[0]);
                if (Double.isFinite(uav)) {
                    byUav.computeIfAbsent((int) uav, k -> new Points()).add(CsvColumns.number(f[1]),
                            CsvColumns.number(f[2]));
                }
            });
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
        return byUav;
    }

    private static ChartPicture separationChart(Inputs in, Path separation) {
        Points closest = new Points();
        try {
            CsvColumns.read(separation, List.of("time_s", "separation_m"),
                    f -> closest.add(CsvColumns.number(f[0]), CsvColumns.number(f[1])));
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
        var chart = Charts.lines("Separation of the closest two UAVs (mbcap)", "time (s)",
                "horizontal separation (m)", List.of(new Charts.Line("closest two flying UAVs", UavPalette.color(0),
                        closest)));
        Charts.markY(chart, in.config().collision().distanceM(), "collision distance "
                + fmt(in.config().collision().distanceM()) + " m", new Color(0xE53935));
        Path states = in.folder().resolve(MBCAP_STATES);
        if (Files.isRegularFile(states)) {
            List<String[]> changes = new ArrayList<>();
            try {
                CsvColumns.read(states, List.of("time_s", "uav", "to"), f -> changes.add(f.clone()));
            } catch (IOException e) {
                throw new java.io.UncheckedIOException(e);
            }
            for (String[] c : changes) {
                double t = CsvColumns.number(c[0]);
                if (Double.isFinite(t)) {
                    Charts.markX(chart, t, changes.size() <= MAX_MARK_LABELS ? "UAV " + c[1] + " " + c[2] : null,
                            stateColour(c[2]));
                }
            }
        }
        return chart;
    }

    private static Color stateColour(String state) {
        return switch (state) {
            case "NORMAL" -> new Color(0x2CA02C);
            case "STAND_STILL" -> new Color(0xFF7F0E);
            case "MOVING_ASIDE" -> new Color(0x9467BD);
            case "GO_ON_PLEASE" -> new Color(0x17BECF);
            case "OVERTAKING" -> new Color(0x1F77B4);
            case "EMERGENCY_LAND" -> new Color(0xD62728);
            default -> Color.GRAY;
        };
    }

    /** Whether a CSV file exists with at least one row after its header. */
    private static boolean hasRows(Path csv) {
        if (!Files.isRegularFile(csv)) {
            return false;
        }
        try (BufferedReader r = Files.newBufferedReader(csv, StandardCharsets.UTF_8)) {
            if (r.readLine() == null) {
                return false;
            }
            String line;
            while ((line = r.readLine()) != null) {
                if (!line.isBlank()) {
                    return true;
                }
            }
            return false;
        } catch (IOException e) {
            return false;
        }
    }

    private static String fmt(double v) {
        return v == Math.rint(v) ? Long.toString((long) v) : String.format(java.util.Locale.ROOT, "%.1f", v);
    }
}
