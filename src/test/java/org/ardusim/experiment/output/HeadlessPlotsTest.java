package org.ardusim.experiment.output;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * The pictures need no display: a JVM started with {@code java.awt.headless=true} and no {@code DISPLAY} (the
 * run command on a server, CI) draws and writes every one.
 */
class HeadlessPlotsTest {
    @TempDir
    Path out;

    @Test
    @Timeout(120)
    void aHeadlessJvmWithoutADisplayWritesEveryPicture() throws Exception {
        Path java = Path.of(System.getProperty("java.home"), "bin", "java");
        ProcessBuilder pb = new ProcessBuilder(java.toString(), "-Djava.awt.headless=true", "-cp",
                System.getProperty("java.class.path"), HeadlessPlotsMain.class.getName(), out.toString())
                .redirectErrorStream(true);
        pb.environment().remove("DISPLAY");
        pb.environment().remove("WAYLAND_DISPLAY");
        Process p = pb.start();
        byte[] output = p.getInputStream().readAllBytes();
        assertThat(p.waitFor(60, TimeUnit.SECONDS)).isTrue();
        String text = new String(output, StandardCharsets.UTF_8);
        assertThat(p.exitValue()).as(text).isZero();
        assertThat(text).contains("headless=true").contains("plots: 5 of 5 pictures");
        Path folder = Path.of(text.lines().filter(l -> l.startsWith("folder=")).findFirst().orElseThrow()
                .substring("folder=".length()));
        List<String> plots = ResultsChecks.plotFiles(folder);
        assertThat(plots).containsExactly("altitude.png", "map.png", "radio_frames.png", "radio_losses.png",
                "speed.png");
        for (String f : plots) {
            ResultsChecks.assertPicture(folder.resolve(RunPlots.FOLDER).resolve(f));
        }
        ResultsChecks.assertOnlyLocalLinks(ResultsChecks.parseXhtml(folder.resolve(ResultsWriter.REPORT_HTML)));
    }
}
