package org.ardusim.experiment.study;

import java.awt.Color;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.TreeMap;
import org.ardusim.experiment.study.Study.Done;
import org.ardusim.plot.ChartPicture;
import org.ardusim.plot.Charts;
import org.ardusim.plot.Points;
import org.jfree.chart.ChartFactory;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.plot.CategoryPlot;
import org.jfree.chart.plot.PlotOrientation;
import org.jfree.chart.renderer.category.BoxAndWhiskerRenderer;
import org.jfree.data.category.DefaultCategoryDataset;
import org.jfree.data.statistics.BoxAndWhiskerItem;
import org.jfree.data.statistics.DefaultBoxAndWhiskerCategoryDataset;

/**
 * The study's files: {@code runs.csv} (one row per run), {@code lag_progress.csv}, {@code cpu_split.csv},
 * {@code soak.csv}, the pictures (PNG, drawn with the project's charts) and {@code summary.md} (the tables
 * docs/benchmarks.md quotes, with the largest UAV count in soft real time).
 */
final class StudyReport {
    /** Soft real time, the design target: mean lag under this... */
    static final double SOFT_MEAN_S = 0.1;
    /** ...and maximum lag under this. */
    static final double SOFT_MAX_S = 0.5;
    /** ...and the vehicles' clocks at least this fraction of the asked rate (the experiment clock follows them). */
    static final double MIN_CLOCK = 0.99;
    /** The soak's warm-up, at most: its ranges are read from this long (or a third of the test) into the test. */
    static final double SOAK_WARM_UP_S = 300;
    /** ...and up to this long (or a third of the test) before its end. */
    static final double SOAK_ENDING_S = 60;
    private static final int W = 1000;
    private static final int H = 560;
    private static final Color QUIET = new Color(0x2E7D32);
    private static final Color COMMS = new Color(0x1565C0);

    private StudyReport() {
    }

    /** One load-test UAV count with one traffic setting, its repetitions pooled. */
    record Point(String part, int uavs, boolean comms, int runs, int failed, double lagMean, double lagMedian,
            double lagP95, double lagMax, double cpuMean, double rssPeak, double carrierPercent,
            double collisionPercent, double readyS, double[] lags, Map<Double, double[]> byMark,
            Map<String, Double> cpuSplit, double vehicleClock) {
        /** Mean and max lag under the limits, with the vehicles' clocks at the asked rate (else lags mislead). */
        boolean softRealTime() {
            return failed == 0 && lags.length > 0 && lagMean < SOFT_MEAN_S && lagMax < SOFT_MAX_S
                    && !(vehicleClock < MIN_CLOCK);
        }
    }

    static void write(StudyPlan plan, Path out, List<Done> done, Optional<Path> sitl) throws IOException {
        List<String> rows = new ArrayList<>();
        for (Done d : done) {
            rows.add(runRow(d));
        }
        Study.writeCsv(out.resolve("runs.csv"), "part,id,uavs,communications,repetition,outcome,wall_s,ready_s,"
                + "cpu_mean_percent,rss_peak_mb,heap_peak_mb,threads_max,threads_left,sockets_left,lag_mean_s,"
                + "lag_median_s,lag_p95_s,lag_max_s,sent,waited_carrier,collided,potentially_received,delivered,"
                + "carrier_wait_percent,collision_percent,flight_time_mean_s,vehicle_clock,paced_lowest,failure", rows);
        List<Point> points = points(done);
        writePoints(out, points);
        StringBuilder md = new StringBuilder("# Study `" + plan.name() + "`\n\n");
        md.append(String.format(Locale.ROOT, "Machine: %d cores, %s; Java %s; %d runs.%n%n",
                Runtime.getRuntime().availableProcessors(), cpuModel(), System.getProperty("java.version"),
                done.size()));
        loadTestTables(md, points, plan);
        sitlTable(md, done, plan, sitl);
        soak(out, md, done);
        Files.writeString(out.resolve("summary.md"), md, StandardCharsets.UTF_8);
    }

    private static String runRow(Done d) {
        Study.Run r = d.run();
        if (d.figures().isEmpty()) {
            return String.format(Locale.ROOT, "%s,%s,%d,%b,%d,FAILED,%.1f,,,,,,,,,,,,,,,,,,,,,,%s", r.part(), r.id(),
                    r.uavs(), r.communications(), r.repetition(), d.wallS(), csvText(d.failure()));
        }
        RunFigures f = d.figures().get();
        long sent = f.radio().getOrDefault("sent", 0L);
        long waited = f.radio().getOrDefault("waitedCarrier", 0L);
        long collided = f.radio().getOrDefault("collided", 0L);
        long potential = f.radio().getOrDefault("potentiallyReceived", 0L);
        return String.format(Locale.ROOT, "%s,%s,%d,%b,%d,%s,%.1f,%.1f,%.1f,%.1f,%.1f,%d,%d,%d,%.4f,%.4f,%.4f,%.4f,"
                        + "%d,%d,%d,%d,%d,%.2f,%.2f,%.1f,%.3f,%.3f,%s", r.part(), r.id(), r.uavs(), r.communications(),
                r.repetition(), f.outcome(), d.wallS(), f.readyS(), f.cpuMeanPercent(), f.rssPeakMb(), f.heapPeakMb(),
                f.threadsMax(), f.threadsLeft(), f.socketsLeft(), RunFigures.mean(f.lagsS()),
                RunFigures.quantile(f.lagsS(), 0.5), RunFigures.quantile(f.lagsS(), 0.95),
                f.lagsS().length == 0 ? Double.NaN : f.lagsS()[f.lagsS().length - 1], sent, waited, collided,
                potential, f.radio().getOrDefault("delivered", 0L), percent(waited, sent),
                percent(collided, potential), f.flightTimeMeanS(), f.vehicleClock(), f.pacedLowest(),
                csvText(d.failure()));
    }

    private static List<Point> points(List<Done> done) {
        Map<String, List<Done>> groups = new LinkedHashMap<>();
        for (Done d : done) {
            String part = d.run().part();
            if (part.equals("loadtest") || part.equals("beyond")) {
                groups.computeIfAbsent(part + "|" + d.run().uavs() + "|" + d.run().communications(),
                        k -> new ArrayList<>()).add(d);
            }
        }
        List<Point> out = new ArrayList<>();
        for (List<Done> g : groups.values()) {
            Study.Run r = g.get(0).run();
            List<double[]> lags = new ArrayList<>();
            Map<Double, List<double[]>> marks = new TreeMap<>();
            Map<String, Double> split = new LinkedHashMap<>();
            double cpu = 0;
            double rss = 0;
            double ready = 0;
            double clock = Double.NaN;
            long sent = 0;
            long waited = 0;
            long collided = 0;
            long potential = 0;
            int ok = 0;
            for (Done d : g) {
                if (d.figures().isEmpty()) {
                    continue;
                }
                RunFigures f = d.figures().get();
                ok++;
                lags.add(f.lagsS());
                f.lagByMark().forEach((m, v) -> marks.computeIfAbsent(m, k -> new ArrayList<>()).add(v));
                f.testCpuS().forEach((k, v) -> split.merge(k, v, Double::sum));
                cpu += f.cpuMeanPercent();
                rss = Math.max(rss, f.rssPeakMb());
                ready += f.readyS();
                if (Double.isFinite(f.vehicleClock())) {
                    clock = Double.isNaN(clock) ? f.vehicleClock() : Math.min(clock, f.vehicleClock());
                }
                sent += f.radio().getOrDefault("sent", 0L);
                waited += f.radio().getOrDefault("waitedCarrier", 0L);
                collided += f.radio().getOrDefault("collided", 0L);
                potential += f.radio().getOrDefault("potentiallyReceived", 0L);
            }
            double[] all = lags.stream().flatMapToDouble(Arrays::stream).sorted().toArray();
            Map<Double, double[]> byMark = new TreeMap<>();
            marks.forEach((m, v) -> byMark.put(m, v.stream().flatMapToDouble(Arrays::stream).sorted().toArray()));
            out.add(new Point(r.part(), r.uavs(), r.communications(), g.size(), g.size() - ok, RunFigures.mean(all),
                    RunFigures.quantile(all, 0.5), RunFigures.quantile(all, 0.95),
                    all.length == 0 ? Double.NaN : all[all.length - 1], ok == 0 ? Double.NaN : cpu / ok,
                    ok == 0 ? Double.NaN : rss, percent(waited, sent), percent(collided, potential),
                    ok == 0 ? Double.NaN : ready / ok, all, byMark, split, clock));
        }
        return out;
    }

    private static void writePoints(Path out, List<Point> points) throws IOException {
        List<String> progress = new ArrayList<>();
        List<String> split = new ArrayList<>();
        for (Point p : points) {
            p.byMark().forEach((m, v) -> progress.add(String.format(Locale.ROOT, "%s,%d,%b,%.1f,%.4f,%.4f",
                    p.part(), p.uavs(), p.comms(), m, RunFigures.mean(v), v[v.length - 1])));
            double total = p.cpuSplit().values().stream().mapToDouble(Double::doubleValue).sum();
            p.cpuSplit().forEach((k, v) -> split.add(String.format(Locale.ROOT, "%s,%d,%b,%s,%.2f,%.1f", p.part(),
                    p.uavs(), p.comms(), k, v, total > 0 ? 100 * v / total : 0)));
        }
        Study.writeCsv(out.resolve("lag_progress.csv"), "part,uavs,communications,mark_m,lag_mean_s,lag_max_s",
                progress);
        Study.writeCsv(out.resolve("cpu_split.csv"), "part,uavs,communications,cpu_part,test_cpu_s,percent", split);
        List<Point> lt = points.stream().filter(p -> p.lags().length > 0).toList();
        if (!lt.isEmpty()) {
            lagBoxes(lt).writePng(out.resolve("lag_box.png"), W, H);
            lagProgress(lt).writePng(out.resolve("lag_progress.png"), W, H);
        }
        List<Point> measured = points.stream().filter(p -> Double.isFinite(p.cpuMean())).toList();
        if (!measured.isEmpty()) {
            versusN("Simulator CPU while flying (mean)", "CPU % (100 = one core)", measured, Point::cpuMean, null)
                    .writePng(out.resolve("cpu.png"), W, H);
            ChartPicture rss = versusN("Simulator memory over the whole run (peak RSS, writing included)", "MB",
                    measured, Point::rssPeak, null);
            Charts.markY(rss, 1024, "1 GB", new Color(0xC62828));
            rss.writePng(out.resolve("rss.png"), W, H);
            cpuSplit(measured).writePng(out.resolve("cpu_split.png"), W, H);
        }
        List<Point> comms = measured.stream().filter(Point::comms).toList();
        if (!comms.isEmpty()) {
            ChartPicture radio = Charts.lines("Radio channel: waits for carrier and collisions", "UAVs", "%",
                    List.of(new Charts.Line("frames that waited for the carrier (% of sent)", COMMS,
                                    series(comms, Point::carrierPercent)),
                            new Charts.Line("collided receptions (% of receptions in range)", new Color(0xC62828),
                                    series(comms, Point::collisionPercent))));
            Charts.markX(radio, capacityUavs(705, 5), "channel capacity (5 × 705 B/s per UAV)", Color.DARK_GRAY);
            radio.writePng(out.resolve("radio.png"), W, H);
        }
    }

    /** UAVs at which {@code perUavPps} frames/s of {@code bytes} fill an 802.11a 6 Mbps channel. */
    static double capacityUavs(int bytes, double perUavPps) {
        int l = bytes + 8 + 20 + 8 + 24 + 4;
        double airtimeUs = 20 + 4 * Math.ceil((16 + 8.0 * l + 6) / 24);
        return 1e6 / airtimeUs / perUavPps;
    }

    private static ChartPicture lagBoxes(List<Point> points) {
        DefaultBoxAndWhiskerCategoryDataset data = new DefaultBoxAndWhiskerCategoryDataset();
        for (Point p : points) {
            double[] v = p.lags();
            double q1 = RunFigures.quantile(v, 0.25);
            double q3 = RunFigures.quantile(v, 0.75);
            double iqr = q3 - q1;
            double lo = v[0];
            double hi = v[v.length - 1];
            for (double x : v) {
                if (x >= q1 - 1.5 * iqr) {
                    lo = x;
                    break;
                }
            }
            for (int i = v.length - 1; i >= 0; i--) {
                if (v[i] <= q3 + 1.5 * iqr) {
                    hi = v[i];
                    break;
                }
            }
            data.add(new BoxAndWhiskerItem(p.lagMean(), p.lagMedian(), q1, q3, lo, hi, v[0], v[v.length - 1],
                    List.of()), p.comms() ? "with communications" : "without communications",
                    label(p));
        }
        JFreeChart c = ChartFactory.createBoxAndWhiskerChart("Lag at every 5 m mark against a single UAV "
                + "(box: quartiles, whiskers: 1.5 IQR, dot: mean)", "UAVs", "lag, s", data, true);
        BoxAndWhiskerRenderer r = new BoxAndWhiskerRenderer();
        r.setMeanVisible(true);
        r.setMaximumBarWidth(0.05);
        r.setSeriesPaint(0, QUIET);
        r.setSeriesPaint(1, COMMS);
        ((CategoryPlot) c.getPlot()).setRenderer(r);
        Charts.style(c);
        return new ChartPicture(c);
    }

    /** The UAV count; a count of the plan's {@code beyond} part (its own, usually shorter, path) marked "b". */
    private static String label(Point p) {
        return p.uavs() + (p.part().equals("beyond") ? " b" : "");
    }

    private static ChartPicture lagProgress(List<Point> points) {
        List<Charts.Line> lines = new ArrayList<>();
        int i = 0;
        for (Point p : points) {
            Points pts = new Points(p.byMark().size());
            p.byMark().forEach((m, v) -> pts.add(m, RunFigures.mean(v)));
            float shade = points.size() <= 1 ? 0 : (float) i++ / (points.size() - 1);
            Color base = p.comms() ? COMMS : QUIET;
            lines.add(new Charts.Line(p.uavs() + " UAVs" + (p.comms() ? ", comms" : ""),
                    blend(base, shade), pts));
        }
        return Charts.lines("Mean lag along the path", "distance flown, m", "lag, s", lines);
    }

    private static Color blend(Color c, float t) {
        float k = 0.35f + 0.65f * t;
        return new Color(Math.round(255 - (255 - c.getRed()) * k), Math.round(255 - (255 - c.getGreen()) * k),
                Math.round(255 - (255 - c.getBlue()) * k));
    }

    private static ChartPicture versusN(String title, String y, List<Point> points,
            java.util.function.ToDoubleFunction<Point> value, Color only) {
        List<Charts.Line> lines = new ArrayList<>();
        List<Point> quiet = points.stream().filter(p -> !p.comms()).toList();
        List<Point> comms = points.stream().filter(Point::comms).toList();
        if (!quiet.isEmpty()) {
            lines.add(new Charts.Line("without communications", QUIET, series(quiet, value)));
        }
        if (!comms.isEmpty()) {
            lines.add(new Charts.Line("with communications", COMMS, series(comms, value)));
        }
        return Charts.lines(title, "UAVs", y, lines);
    }

    private static Points series(List<Point> points, java.util.function.ToDoubleFunction<Point> value) {
        Points p = new Points(points.size());
        points.stream().sorted((a, b) -> Integer.compare(a.uavs(), b.uavs()))
                .filter(x -> Double.isFinite(value.applyAsDouble(x))).forEach(x -> p.add(x.uavs(),
                        value.applyAsDouble(x)));
        return p;
    }

    private static ChartPicture cpuSplit(List<Point> points) {
        DefaultCategoryDataset data = new DefaultCategoryDataset();
        for (Point p : points) {
            double total = p.cpuSplit().values().stream().mapToDouble(Double::doubleValue).sum();
            String col = label(p) + (p.comms() ? " c" : "");
            p.cpuSplit().forEach((k, v) -> data.addValue(total > 0 ? 100 * v / total : 0, k, col));
        }
        JFreeChart c = ChartFactory.createStackedBarChart("Where the CPU goes while flying (c: with communications)",
                "UAVs", "% of the process's CPU", data, PlotOrientation.VERTICAL, true, false, false);
        Charts.style(c);
        // "1000 c" is wider than a bar when there are 18: let a label take two bars' width rather than be cut
        c.getCategoryPlot().getDomainAxis().setMaximumCategoryLabelWidthRatio(2f);
        return new ChartPicture(c);
    }

    private static void loadTestTables(StringBuilder md, List<Point> points, StudyPlan plan) {
        if (points.isEmpty()) {
            return;
        }
        md.append("## Load test (every UAV on one straight overlapped path)\n\n");
        md.append("| UAVs | comms | runs | lag mean s | median s | p95 s | max s | vehicle clock | soft real time | "
                + "CPU % | RSS peak MB | ready s | carrier wait % | collided % |\n");
        md.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        for (Point p : points) {
            md.append(String.format(Locale.ROOT, "| %s | %s | %d%s | %.3f | %.3f | %.3f | %.3f | %.2f× | %s | %.0f | "
                            + "%.0f | %.1f | %s | %s |%n", label(p), p.comms() ? "yes" : "no", p.runs(),
                    p.failed() > 0 ? " (" + p.failed() + " failed)" : "", p.lagMean(), p.lagMedian(), p.lagP95(),
                    p.lagMax(), p.vehicleClock(), p.lags().length == 0 ? "—" : p.softRealTime() ? "yes" : "no",
                    p.cpuMean(),
                    p.rssPeak(), p.readyS(), p.comms() ? String.format(Locale.ROOT, "%.1f", p.carrierPercent()) : "—",
                    p.comms() ? String.format(Locale.ROOT, "%.1f", p.collisionPercent()) : "—"));
        }
        if (plan.beyond() != null && points.stream().anyMatch(p -> p.part().equals("beyond"))) {
            md.append(String.format(Locale.ROOT, "%nb: the plan's `beyond` part, on its own path of %.0f m.%n",
                    plan.beyond().lengthM()));
        }
        for (boolean comms : new boolean[] {false, true}) {
            Optional<Point> best = Optional.empty();
            for (Point p : points) {
                if (p.comms() == comms && p.part().equals("loadtest") && p.lags().length > 0) {
                    if (!p.softRealTime()) {
                        break;
                    }
                    best = Optional.of(p);
                }
            }
            if (points.stream().anyMatch(p -> p.comms() == comms)) {
                md.append(String.format(Locale.ROOT, "%nLargest UAV count in soft real time (mean lag < %.1f s and "
                        + "max < %.1f s, the vehicles' clocks at ≥ %.2f× of the asked rate, every smaller count too) "
                        + "%s communications: **%s**.%n", SOFT_MEAN_S, SOFT_MAX_S, MIN_CLOCK,
                        comms ? "with" : "without", best.map(p -> String.valueOf(p.uavs())).orElse("none")));
            }
        }
        md.append("\n");
    }

    private static void sitlTable(StringBuilder md, List<Done> done, StudyPlan plan, Optional<Path> sitl) {
        if (plan.sitl() == null) {
            return;
        }
        md.append("## SITL backend (one ArduCopter SITL process per UAV, straight mission)\n\n");
        if (sitl.isEmpty()) {
            md.append("Skipped: no SITL binary.\n\n");
            return;
        }
        double base = Double.NaN;
        md.append("| UAVs | outcome | ready s | CPU % Java | CPU % SITL | RSS peak MB Java | RSS peak MB SITL | "
                + "RSS peak MB all | flight s (mean) | slow-down vs 1 |\n");
        md.append("|---|---|---|---|---|---|---|---|---|---|\n");
        for (Done d : done) {
            if (!d.run().part().equals("sitl")) {
                continue;
            }
            if (d.figures().isEmpty()) {
                md.append("| ").append(d.run().uavs()).append(" | FAILED: ").append(d.failure()).append(" ||||||||\n");
                continue;
            }
            RunFigures f = d.figures().get();
            if (d.run().uavs() == 1) {
                base = f.flightTimeMeanS();
            }
            md.append(String.format(Locale.ROOT, "| %d | %s | %.1f | %.0f | %.0f | %.0f | %.0f | %.0f | %.1f | %s |%n",
                    d.run().uavs(), f.outcome(), f.readyS(), f.cpuMeanPercent(), f.childCpuMeanPercent(),
                    f.rssPeakMb(), f.childRssPeakMb(), f.totalRssPeakMb(), f.flightTimeMeanS(),
                    Double.isFinite(base) ? String.format(Locale.ROOT, "%.3f", f.flightTimeMeanS() / base) : "—"));
        }
        md.append("\n");
    }

    private static void soak(Path out, StringBuilder md, List<Done> done) throws IOException {
        for (Done d : done) {
            if (!d.run().part().equals("soak") || d.figures().isEmpty()) {
                continue;
            }
            Path runDir = out.resolve("runs").resolve(d.run().id());
            Optional<Path> folder;
            try (var s = Files.list(runDir)) {
                folder = s.filter(p -> Files.isRegularFile(p.resolve("resources.csv"))).findFirst();
            }
            if (folder.isEmpty()) {
                continue;
            }
            List<String[]> rows = RunFigures.csv(folder.get().resolve("resources.csv"));
            List<String> kept = new ArrayList<>();
            Points rss = new Points();
            Points heap = new Points();
            Points threads = new Points();
            Points files = new Points();
            Points sockets = new Points();
            double next = 0;
            // after the warm-up, while the test runs: the ranges that show growth, or none
            double[] rssRange = {Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY};
            double[] threadRange = rssRange.clone();
            double[] fileRange = rssRange.clone();
            List<String[]> test = rows.stream().filter(r -> r[1].equals("TEST_IN_PROGRESS")).toList();
            double testStartS = test.isEmpty() ? 0 : Double.parseDouble(test.get(0)[0]);
            double testS = test.isEmpty() ? 0 : Double.parseDouble(test.get(test.size() - 1)[0]) - testStartS;
            double warmUpS = Math.min(SOAK_WARM_UP_S, testS / 3);
            double endingS = Math.min(SOAK_ENDING_S, testS / 3);   // the protocol's threads end in it
            for (String[] r : test) {
                double t = Double.parseDouble(r[0]) - testStartS;
                if (t >= warmUpS && t <= testS - endingS) {
                    widen(rssRange, Double.parseDouble(r[3]));
                    widen(threadRange, Integer.parseInt(r[7]));
                    widen(fileRange, Integer.parseInt(r[8]));
                }
            }
            for (String[] r : rows) {
                double t = Double.parseDouble(r[0]);
                if (t + 1e-9 < next && !r[1].equals("ENDED")) {
                    continue;   // every 10 s, and the last row
                }
                next = t + 10;
                kept.add(String.join(",", r));
                rss.add(t / 60, Double.parseDouble(r[3]));
                heap.add(t / 60, Double.parseDouble(r[5]));
                threads.add(t / 60, Integer.parseInt(r[7]));
                files.add(t / 60, Integer.parseInt(r[8]));
                sockets.add(t / 60, Integer.parseInt(r[9]));
            }
            Study.writeCsv(out.resolve("soak.csv"), org.ardusim.experiment.ProcessMonitor.RESOURCES_HEADER, kept);
            Charts.lines("Soak: memory, " + d.run().uavs() + " UAVs", "minutes", "MB",
                    List.of(new Charts.Line("RSS", COMMS, rss), new Charts.Line("heap used", QUIET, heap)))
                    .writePng(out.resolve("soak_memory.png"), W, H);
            Charts.lines("Soak: threads, open files and sockets, " + d.run().uavs() + " UAVs", "minutes", "count",
                    List.of(new Charts.Line("threads", COMMS, threads), new Charts.Line("open files", QUIET, files),
                            new Charts.Line("sockets", new Color(0xEF6C00), sockets)))
                    .writePng(out.resolve("soak_handles.png"), W, H);
            RunFigures f = d.figures().get();
            String[] last = rows.get(rows.size() - 1);
            md.append(String.format(Locale.ROOT, "## Soak%n%n%d UAVs for %.0f min: %s; RSS peak %.0f MB; at the end "
                            + "(state %s) %s threads, %s open files, %s sockets.%n%n", d.run().uavs(), d.wallS() / 60,
                    f.outcome(), f.rssPeakMb(), last[1], last[7], last[8], last[9]));
            if (rssRange[0] <= rssRange[1]) {
                md.append(String.format(Locale.ROOT, "After the warm-up (from %.1f min into the test to %.1f min before "
                                + "its end, when the UAVs land): RSS %.0f–%.0f MB, threads %.0f–%.0f, open files "
                                + "%.0f–%.0f.%n%n", warmUpS / 60, endingS / 60,
                        rssRange[0], rssRange[1], threadRange[0], threadRange[1], fileRange[0], fileRange[1]));
            }
        }
    }

    private static void widen(double[] range, double v) {
        range[0] = Math.min(range[0], v);
        range[1] = Math.max(range[1], v);
    }

    private static double percent(long part, long whole) {
        return whole == 0 ? 0 : 100.0 * part / whole;
    }

    private static String csvText(String s) {
        return s == null ? "" : s.replace(',', ';').replace('\n', ' ');
    }

    static String cpuModel() {
        try {
            for (String l : Files.readAllLines(Path.of("/proc/cpuinfo"), StandardCharsets.ISO_8859_1)) {
                if (l.startsWith("model name")) {
                    return l.substring(l.indexOf(':') + 1).strip();
                }
            }
        } catch (IOException e) {
            return "CPU model unknown";
        }
        return "CPU model unknown";
    }
}
