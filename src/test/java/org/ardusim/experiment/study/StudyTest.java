package org.ardusim.experiment.study;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import com.google.gson.JsonParser;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.CopyOnWriteArrayList;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/** A small study end to end: real runs in their own JVMs, then its CSV files, pictures and summary. */
class StudyTest {
    @TempDir
    Path dir;

    @Test
    @Timeout(400)
    void aSmallPlanRunsEveryRunInItsOwnJvmAndWritesDataPlotsAndSummary() throws Exception {
        StudyPlan plan = StudyPlan.parse(JsonParser.parseString("""
                {"name": "tiny",
                 "loadtest": {"uavs": [1, 3], "communications": [false, true], "repetitions": 1, "lengthM": 40,
                              "speedup": 4},
                 "sitl": {"uavs": [1]},
                 "soak": {"uavs": 2, "minutes": 0.5, "speedup": 5}}"""), "tiny");
        List<String> heard = new CopyOnWriteArrayList<>();
        int failed = new Study(plan, dir, Optional.empty(), heard::add).run();
        assertThat(failed).as(String.join("\n", heard)).isZero();
        assertThat(heard).anyMatch(l -> l.startsWith("study tiny: run 1/7 loadtest-ref-quiet"))
                .anyMatch(l -> l.contains("SITL part skipped: no ArduCopter SITL binary"))
                .anyMatch(l -> l.startsWith("study tiny: 7 runs, 0 failed"));

        List<String[]> runs = RunFigures.csv(dir.resolve("runs.csv"));
        assertThat(runs).hasSize(7);   // 2 references, 2 counts x 2 traffic settings, the soak
        for (String[] r : runs) {
            assertThat(r[5]).as("outcome of %s", r[1]).isEqualTo("COMPLETED");
            assertThat(Double.parseDouble(r[7])).as("ready s of %s", r[1]).isPositive();
            assertThat(Double.parseDouble(r[9])).as("RSS peak MB of %s", r[1]).isGreaterThan(20);
            assertThat(Integer.parseInt(r[13])).as("sockets left open at the end of %s", r[1]).isZero();
            assertThat(Integer.parseInt(r[12])).as("threads left at the end of %s", r[1]).isLessThanOrEqualTo(0);
            long sent = Long.parseLong(r[18]);
            if (r[3].equals("true")) {
                assertThat(sent).as("frames sent in %s", r[1]).isPositive();
            } else {
                assertThat(sent).as("frames sent in %s", r[1]).isZero();
            }
        }
        List<String> withLags = new ArrayList<>();
        for (String[] r : runs) {
            if (r[0].equals("loadtest")) {
                withLags.add(r[1]);
                assertThat(Double.parseDouble(r[17])).as("max lag of %s", r[1]).isLessThan(5);
            }
        }
        assertThat(withLags).containsExactly("loadtest-n1-quiet-r1", "loadtest-n3-quiet-r1", "loadtest-n1-comms-r1",
                "loadtest-n3-comms-r1");
        assertThat(RunFigures.csv(dir.resolve("lag_progress.csv"))).hasSize(4 * 7);   // 7 marks of 5 m in 40 m
        assertThat(RunFigures.csv(dir.resolve("cpu_split.csv"))).anyMatch(r -> r[3].equals("physics")
                && Double.parseDouble(r[4]) > 0);
        for (String png : List.of("lag_box", "lag_progress", "cpu", "rss", "radio", "cpu_split", "soak_memory",
                "soak_handles")) {
            BufferedImage img = ImageIO.read(dir.resolve(png + ".png").toFile());
            assertThat(img).as(png).isNotNull();
            assertThat(img.getWidth()).isEqualTo(1000);
        }
        List<String[]> soak = RunFigures.csv(dir.resolve("soak.csv"));
        assertThat(soak.get(soak.size() - 1)[1]).isEqualTo("ENDED");
        String md = Files.readString(dir.resolve("summary.md"));
        assertThat(md).contains("| 3 | yes |").contains("Largest UAV count in soft real time")
                .contains("Skipped: no SITL binary.").contains("## Soak")
                .containsPattern("After the warm-up \\(from [0-9.]+ min into the test to [0-9.]+ min before its "
                        + "end, when the UAVs land\\): RSS [0-9]+–[0-9]+ MB");
    }

    @Test
    void aBadPlanIsRefusedInOneLineNamingTheKey() throws Exception {
        Path f = dir.resolve("bad.json");
        Files.writeString(f, "{\"loadtest\": {\"uavs\": [1, 0]}}");
        assertThatThrownBy(() -> StudyPlan.read(f)).hasMessage(f + ": loadtest.uavs must be 1..5000, got 0");
        Files.writeString(f, "{\"loadtest\": {\"uavs\": [1], \"lenghtM\": 3}}");
        assertThatThrownBy(() -> StudyPlan.read(f)).hasMessageStartingWith(f + ": unknown key loadtest.lenghtM");
        Files.writeString(f, "{\"name\": \"x\"}");
        assertThatThrownBy(() -> StudyPlan.read(f)).hasMessageContaining("the plan has no part");
        assertThat(StudyPlan.read(Path.of("scripts/study-plans/full.json")).loadtest().uavs())
                .containsExactly(1, 25, 50, 100, 200, 400, 700, 1000);
        assertThat(StudyPlan.read(Path.of("scripts/study-plans/short.json")).name()).isEqualTo("short");
    }

    @Test
    @Timeout(300)
    void resumeKeepsTheRunsThatRanTheSameCommandToTheirEndAndRunsOnlyTheRest() throws Exception {
        String tiny = """
                {"name": "resume", "loadtest": {"uavs": [1], "communications": [false], "repetitions": %d,
                 "lengthM": 20, "speedup": 10}}""";
        StudyPlan one = StudyPlan.parse(JsonParser.parseString(tiny.formatted(1)), "resume");
        List<String> first = new CopyOnWriteArrayList<>();
        assertThat(new Study(one, dir, Optional.empty(), first::add).run()).as(String.join("\n", first)).isZero();
        List<String> rows = Files.readAllLines(dir.resolve("runs.csv"));
        assertThat(rows).hasSize(3);   // header, the reference, one run

        // the same plan again: nothing runs, the study's files are written from the runs kept
        List<String> again = new CopyOnWriteArrayList<>();
        assertThat(new Study(one, dir, Optional.empty(), again::add, true).run()).isZero();
        assertThat(again).filteredOn(l -> l.contains(" run ")).containsExactly(
                "study resume: run 1/2 loadtest-ref-quiet kept from the earlier study",
                "study resume: run 2/2 loadtest-n1-quiet-r1 kept from the earlier study");
        assertThat(Files.readAllLines(dir.resolve("runs.csv"))).isEqualTo(rows);

        // one more repetition: only it runs; a run cut short (its folder without the arguments file) runs again
        Files.delete(dir.resolve("runs/loadtest-n1-quiet-r1").resolve(Study.ARGS_FILE));
        StudyPlan two = StudyPlan.parse(JsonParser.parseString(tiny.formatted(2)), "resume");
        List<String> grown = new CopyOnWriteArrayList<>();
        assertThat(new Study(two, dir, Optional.empty(), grown::add, true).run()).as(String.join("\n", grown))
                .isZero();
        assertThat(grown).filteredOn(l -> l.contains(" run ")).satisfiesExactly(
                l -> assertThat(l).isEqualTo("study resume: run 1/3 loadtest-ref-quiet kept from the earlier study"),
                l -> assertThat(l).startsWith("study resume: run 2/3 loadtest-n1-quiet-r1 (1 UAV)"),
                l -> assertThat(l).startsWith("study resume: run 3/3 loadtest-n1-quiet-r2 (1 UAV)"));
        List<String[]> runs = RunFigures.csv(dir.resolve("runs.csv"));
        assertThat(runs.stream().map(r -> r[1])).containsExactly("loadtest-ref-quiet", "loadtest-n1-quiet-r1",
                "loadtest-n1-quiet-r2");
        assertThat(runs).allMatch(r -> r[5].equals("COMPLETED"));
    }

    @Test
    void aKeptRunsWallTimeRoundsInRunsCsvAsTheFirstStudyRoundedIt() {
        // runs.csv prints wall_s to one decimal; a value next to a rounding edge must come back the same side of it
        for (double wallS : new double[] {6.3496, 6.35, 0.04999, 1234.56789, 1e-7, 59.94999999}) {
            double kept = Study.keptWall(Study.keptWallText(wallS));
            assertThat(String.format(Locale.ROOT, "%.1f", kept)).as("%s", wallS)
                    .isEqualTo(String.format(Locale.ROOT, "%.1f", wallS));
        }
    }

    @Test
    void theChannelIsFullAt190UavsOf5FramesOf705Bytes() {
        assertThat(StudyReport.capacityUavs(705, 5)).isBetween(190.0, 190.2);   // 1052 µs a frame
    }
}
