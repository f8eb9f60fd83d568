package org.ardusim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.ardusim.experiment.output.ResultsChecks;
import org.ardusim.experiment.output.ResultsWriter;
import org.ardusim.experiment.output.RunPlots;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.w3c.dom.Document;

/** {@code ardusim batch} writes index.html beside index.csv, linking every run's report.html. */
class BatchIndexHtmlRunTest {
    @TempDir
    Path dir;

    @Test
    @Timeout(180)
    void aSweepOfTwoRunsGivesAnIndexPageLinkingBothReports() throws Exception {
        Path batch = dir.resolve("sweep.json");
        Files.writeString(batch, """
                {"base": {"missions": {"path": "missions/single-square.waypoints"},
                          "simulation": {"speedup": 20, "timeLimitS": 8}},
                 "vary": {"radio.model": ["UNRESTRICTED", "FIXED_RANGE"]}}
                """);
        Path out = dir.resolve("out");
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        PrintStream oldOut = System.out;
        PrintStream oldErr = System.err;
        int code;
        try {
            System.setOut(new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8));
            System.setErr(new PrintStream(err, true, StandardCharsets.UTF_8));
            code = Main.execute("batch", batch.toString(), "--output", out.toString(), "--base-port", "0");
        } finally {
            System.setOut(oldOut);
            System.setErr(oldErr);
        }
        assertThat(code).as(err.toString(StandardCharsets.UTF_8)).isZero();

        List<String> rows = Files.readAllLines(out.resolve("index.csv"));
        assertThat(rows).hasSize(3);
        Document index = ResultsChecks.parseXhtml(out.resolve("index.html"));
        List<String> links = ResultsChecks.assertOnlyLocalLinks(index);
        List<Path> folders;
        try (var s = Files.list(out)) {
            folders = s.filter(Files::isDirectory).sorted().toList();
        }
        assertThat(folders).hasSize(2);
        for (Path f : folders) {
            String report = f.getFileName() + "/" + ResultsWriter.REPORT_HTML;
            assertThat(links).as("index.html links " + report).contains(report);
            ResultsChecks.assertOnlyLocalLinks(ResultsChecks.parseXhtml(out.resolve(report)));
            assertThat(ResultsChecks.plotFiles(f)).contains("map.png", "altitude.png");
            ResultsChecks.assertPicture(f.resolve(RunPlots.FOLDER).resolve("map.png"));
        }
        assertThat(links).hasSize(3).contains("index.csv");
    }
}
