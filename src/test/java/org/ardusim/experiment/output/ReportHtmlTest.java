package org.ardusim.experiment.output;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.w3c.dom.Document;

/** report.html and index.html are well-formed whatever the texts they carry, and link only files beside them. */
class ReportHtmlTest {
    @TempDir
    Path dir;

    private static final String NASTY = "a <script>alert(1)</script> & b ]]> \"q\" 'a' \u0000\u0007 \uD800 ✓ 🛩";

    @Test
    void anInterruptedRunsPageEscapesEveryTextAndSaysWhichPictureWasNotDrawn() throws Exception {
        var paths = RunPlotsTest.circles(2);
        RunSummary s = new RunSummary("mission", Outcome.INTERRUPTED, "stopped: " + NASTY,
                java.time.Instant.parse("2026-12-12T21:30:05Z"), java.time.Instant.parse("2026-12-12T21:31:10Z"),
                12.5, 3, RunPlotsTest.summary(paths, Map.of(), List.of(), "").uavs(), RadioStatistics.NONE, List.of(),
                NASTY);
        RunPlots.Plot map = new RunPlots.Plot("map", "Map", "the map " + NASTY, 10, 10, () -> null);
        RunPlots.Plot speed = new RunPlots.Plot("speed", "Speed", "speed", 10, 10, () -> null);
        Files.createDirectories(dir.resolve("plots"));
        Files.writeString(dir.resolve("plots/speed.png"), "x");
        Files.writeString(dir.resolve("path_0.csv"), "x");
        Files.writeString(dir.resolve("path_1.csv"), "x");
        Files.writeString(dir.resolve("odd name #1?.csv"), "x");
        Path page = dir.resolve("report.html");
        ReportHtml.write(page, "run <1>", s, List.of(new DrawnPlot(map, Optional.of("OutOfMemoryError: " + NASTY)),
                new DrawnPlot(speed, Optional.empty())), List.of("odd name #1?.csv"));

        Document d = ResultsChecks.parseXhtml(page);
        String text = d.getDocumentElement().getTextContent();
        assertThat(text).contains("Outcome: INTERRUPTED — stopped: a <script>alert(1)</script> & b ]]> \"q\" 'a'")
                .contains("PARTIAL RESULTS, up to the interruption")
                .contains("Map not drawn: OutOfMemoryError").contains("✓ 🛩").contains("run <1>");
        assertThat(ResultsChecks.attributes(d, "img", "src")).containsExactly("plots/speed.png");
        List<String> targets = ResultsChecks.assertOnlyLocalLinks(d);
        assertThat(targets).contains("odd name #1?.csv", "path_0.csv", "path_1.csv", "plots/speed.png");
        for (String t : targets) {
            assertThat(dir.resolve(t)).as(t).exists();
        }
    }

    @Test
    void aBatchIndexLinksEveryRunsReportAndKeepsEveryColumn() throws Exception {
        Path run0 = Files.createDirectories(dir.resolve("2026-12-12_21-30-05_mission"));
        Files.writeString(run0.resolve("report.html"), "<html/>");
        Path run1 = Files.createDirectories(dir.resolve("2026-12-12_21-31-05_mission"));
        Files.writeString(run1.resolve("report.html"), "<html/>");
        Files.writeString(dir.resolve("index.csv"), """
                run,repetition,radio.model,seed,outcome,outcome_reason,folder,test_duration_s
                0,0,UNRESTRICTED,1,COMPLETED,protocol finished,2026-12-12_21-30-05_mission,12.000
                1,0,"FIXED,<b>",2,TIME_LIMIT,"time limit of ""8"" s",2026-12-12_21-31-05_mission,8.000
                2,0,UNRESTRICTED,3,FAILED,bad.waypoints:3: expected 12 fields,,
                """);
        Path index = BatchIndexHtml.write(dir.resolve("index.csv"));

        assertThat(index).isEqualTo(dir.resolve("index.html"));
        Document d = ResultsChecks.parseXhtml(index);
        List<String> targets = ResultsChecks.assertOnlyLocalLinks(d);
        assertThat(targets).containsExactly("index.csv", "2026-12-12_21-30-05_mission/report.html",
                "2026-12-12_21-31-05_mission/report.html");
        assertThat(d.getElementsByTagNameNS("*", "tr").getLength()).as("header and three runs").isEqualTo(4);
        String text = d.getDocumentElement().getTextContent();
        assertThat(text).contains("FIXED,<b>").contains("time limit of \"8\" s").contains("bad.waypoints:3")
                .contains("3 runs");
    }
}
