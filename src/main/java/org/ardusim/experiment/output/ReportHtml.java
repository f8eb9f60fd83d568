package org.ardusim.experiment.output;

import java.io.BufferedWriter;
import java.io.IOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.ardusim.experiment.collision.CollisionEvent;

/**
 * report.html: the run for a browser, opened from its folder — the outcome, the summary, the pictures of
 * {@code plots/} (relative links, each with a caption), the per-UAV figures, the radio counters per UAV, the
 * collisions, the protocol's result and links to every file of the folder. Self-contained: one inline style
 * sheet, no script, nothing from the network. Written as it goes (a row per UAV at a time), so a thousand UAVs
 * never make one large string.
 */
public final class ReportHtml {
    private ReportHtml() {
    }

    /**
     * Writes the page.
     *
     * @param file    where ({@code <folder>/report.html})
     * @param name    the results folder's name (the title)
     * @param s       the run's figures
     * @param plots   the pictures the writer tried to draw, in order
     * @param files   the names of the folder's files to link (path CSVs are linked from the UAV table instead)
     */
    public static void write(Path file, String name, RunSummary s, List<DrawnPlot> plots, List<String> files)
            throws IOException {
        Path tmp = file.resolveSibling(file.getFileName() + ".tmp");
        try (Writer w = new BufferedWriter(Files.newBufferedWriter(tmp, StandardCharsets.UTF_8), 1 << 16)) {
            Html.head(w, "ArduSim results — " + name);
            w.write("<h1>ArduSim results</h1>\n<p class=\"sub\">" + Html.text(name) + "</p>\n");
            w.write("<nav><a href=\"#plots\">Plots</a><a href=\"#uavs\">UAVs</a><a href=\"#radio\">Radio</a>"
                    + "<a href=\"#collisions\">Collisions</a><a href=\"#protocol\">Protocol</a>"
                    + "<a href=\"#files\">Files</a></nav>\n");
            outcome(w, s);
            summary(w, s);
            plots(w, plots);
            uavs(w, s);
            radio(w, s.radio());
            collisions(w, s.collisions());
            w.write("<h2 id=\"protocol\">Protocol result</h2>\n");
            w.write(s.protocolResult().isBlank() ? "<p>(none)</p>\n"
                    : "<pre>" + Html.text(s.protocolResult().strip()) + "</pre>\n");
            files(w, files);
            Html.tail(w);
        }
        Files.move(tmp, file, java.nio.file.StandardCopyOption.REPLACE_EXISTING);
    }

    private static void outcome(Writer w, RunSummary s) throws IOException {
        w.write("<p class=\"outcome " + s.outcome().name() + "\">" + Html.text(ReportText.outcomeLine(s)) + "</p>\n");
    }

    private static void summary(Writer w, RunSummary s) throws IOException {
        w.write("<h2 id=\"summary\">Summary</h2>\n<table>\n");
        row(w, "Protocol", Html.text(s.protocol()));
        row(w, "Started", Html.text(s.startedAt().toString()));
        row(w, "Ended", Html.text(s.endedAt().toString()));
        row(w, "Test duration", Html.number(s.testDurationS(), 1) + " s");
        row(w, "UAVs", String.valueOf(s.uavs().size()));
        row(w, "Seed", String.valueOf(s.seed()));
        row(w, "Collisions", String.valueOf(s.collisions().size()));
        long lost = s.uavs().stream().filter(u -> u.loss().isPresent()).count();
        row(w, "Links lost", String.valueOf(lost));
        Map<String, Long> total = s.radio().total();
        if (!total.isEmpty()) {
            row(w, "Radio frames sent", String.valueOf(total.getOrDefault("sent", 0L)));
            row(w, "Radio frames delivered", String.valueOf(total.getOrDefault("delivered", 0L)));
            row(w, "Radio frames collided", String.valueOf(total.getOrDefault("collided", 0L)));
        }
        w.write("</table>\n");
    }

    private static void row(Writer w, String key, String escapedValue) throws IOException {
        w.write("<tr><th class=\"l\">" + Html.text(key) + "</th><td class=\"l\">" + escapedValue + "</td></tr>\n");
    }

    private static void plots(Writer w, List<DrawnPlot> plots) throws IOException {
        w.write("<h2 id=\"plots\">Plots</h2>\n");
        if (plots.isEmpty()) {
            w.write("<p>No pictures: nothing was recorded.</p>\n");
        }
        for (DrawnPlot d : plots) {
            RunPlots.Plot p = d.plot();
            if (d.written()) {
                w.write("<figure id=\"plot-" + Html.text(p.name()) + "\">\n<a href=\"" + Html.href(p.relativePath())
                        + "\"><img src=\"" + Html.href(p.relativePath()) + "\" alt=\"" + Html.text(p.title())
                        + "\" width=\"" + p.widthPx() + "\" height=\"" + p.heightPx() + "\"/></a>\n<figcaption><b>"
                        + Html.text(p.title()) + "</b> (" + Html.text(p.relativePath()) + "). "
                        + Html.text(p.description()) + "</figcaption>\n</figure>\n");
            } else {
                w.write("<p class=\"missing\" id=\"plot-" + Html.text(p.name()) + "\"><b>" + Html.text(p.title())
                        + "</b> not drawn: " + Html.text(d.failure().orElse("")) + "</p>\n");
            }
        }
    }

    private static void uavs(Writer w, RunSummary s) throws IOException {
        w.write("<h2 id=\"uavs\">UAVs</h2>\n<div class=\"scroll\"><table>\n<thead><tr><th>UAV</th><th>path</th>"
                + "<th>flight time (s)</th><th>distance (m)</th><th>horizontal (m)</th><th>max speed (m/s)</th>"
                + "<th>max height (m)</th><th>battery used (%)</th><th>samples</th><th class=\"l\">link lost</th>"
                + "</tr></thead>\n<tbody>\n");
        for (UavResult u : s.uavs()) {
            FlightStatistics f = u.flight();
            String csv = PathCsv.fileName(u.uav());
            w.write("<tr><td>" + u.uav() + "</td><td><a href=\"" + Html.href(csv) + "\">" + Html.text(csv)
                    + "</a></td><td>" + Html.number(f.flightTimeS(), 1) + "</td><td>" + Html.number(f.distanceM(), 1)
                    + "</td><td>" + Html.number(f.horizontalDistanceM(), 1) + "</td><td>"
                    + Html.number(f.maxSpeedMps(), 2) + "</td><td>" + Html.number(f.maxHeightM(), 1) + "</td><td>"
                    + Html.number(u.batteryUsedPercent(), 1) + "</td><td>" + f.samples() + "</td><td class=\"l\">"
                    + Html.text(u.loss().map(UavLoss::describe).orElse("")) + "</td></tr>\n");
        }
        w.write("</tbody>\n</table></div>\n");
    }

    private static void radio(Writer w, RadioStatistics radio) throws IOException {
        w.write("<h2 id=\"radio\">Radio (frames)</h2>\n");
        if (radio.total().isEmpty()) {
            w.write("<p>No radio statistics.</p>\n");
            return;
        }
        Set<String> names = new LinkedHashSet<>(radio.total().keySet());
        radio.perUav().values().forEach(c -> names.addAll(c.keySet()));
        List<String> columns = new ArrayList<>(names);
        w.write("<div class=\"scroll\"><table>\n<thead><tr><th>UAV</th>");
        for (String c : columns) {
            w.write("<th>" + Html.text(c) + "</th>");
        }
        w.write("</tr></thead>\n<tbody>\n");
        for (var e : radio.perUav().entrySet()) {
            counters(w, "<tr><td>" + e.getKey() + "</td>", e.getValue(), columns);
        }
        counters(w, "<tr class=\"total\"><td>total</td>", radio.total(), columns);
        w.write("</tbody>\n</table></div>\n");
    }

    private static void counters(Writer w, String start, Map<String, Long> c, List<String> columns)
            throws IOException {
        w.write(start);
        for (String k : columns) {
            Long v = c.get(k);
            w.write("<td>" + (v == null ? "–" : v.toString()) + "</td>");
        }
        w.write("</tr>\n");
    }

    private static void collisions(Writer w, List<CollisionEvent> events) throws IOException {
        w.write("<h2 id=\"collisions\">Collisions: " + events.size() + "</h2>\n");
        if (events.isEmpty()) {
            return;
        }
        w.write("<div class=\"scroll\"><table>\n<thead><tr><th>time (s)</th><th>UAV</th><th>UAV</th><th>x (m)</th>"
                + "<th>y (m)</th><th>z (m)</th><th>horizontal distance (m)</th><th>altitude difference (m)</th>"
                + "</tr></thead>\n<tbody>\n");
        for (CollisionEvent e : events) {
            w.write("<tr><td>" + Html.number(e.timeS(), 1) + "</td><td>" + e.uavA() + "</td><td>" + e.uavB()
                    + "</td><td>" + Html.number(e.xM(), 1) + "</td><td>" + Html.number(e.yM(), 1) + "</td><td>"
                    + Html.number(e.zM(), 1) + "</td><td>" + Html.number(e.horizontalDistanceM(), 2) + "</td><td>"
                    + Html.number(e.altitudeDifferenceM(), 2) + "</td></tr>\n");
        }
        w.write("</tbody>\n</table></div>\n");
    }

    private static void files(Writer w, List<String> files) throws IOException {
        w.write("<h2 id=\"files\">Files</h2>\n<ul>\n");
        for (String f : files) {
            w.write("<li><a href=\"" + Html.href(f) + "\">" + Html.text(f) + "</a></li>\n");
        }
        w.write("</ul>\n<p class=\"sub\">Their formats: docs/results.md of ArduSim.</p>\n");
    }
}
