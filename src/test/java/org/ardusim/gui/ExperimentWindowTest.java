package org.ardusim.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Component;
import java.awt.Container;
import java.awt.Graphics2D;
import java.awt.Window;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import javax.swing.JButton;
import javax.swing.JDialog;
import javax.swing.JOptionPane;
import javax.swing.JRootPane;
import org.ardusim.experiment.ExperimentState;
import org.ardusim.experiment.config.ExperimentConfig;
import org.ardusim.experiment.output.Outcome;
import org.ardusim.gui.map.TileSource;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;

/**
 * The whole GUI on a real display: configuration dialog → experiment window → results dialog, with embedded
 * vehicles on ephemeral loopback ports. Also writes the main window mid-flight and the results dialog to
 * {@code target/screenshots/} (copy them to docs/images/).
 */
@ExtendWith(RequiresDisplay.class)
class ExperimentWindowTest {
    private static final Duration WAIT = Duration.ofSeconds(20);
    private static final Duration RUN = Duration.ofSeconds(60);

    @TempDir
    Path dir;

    @AfterEach
    void close() {
        ExperimentWindows.closeAll();
    }

    @Test
    @Timeout(150)
    void aSavedConfigurationRunsTenUavsToTheirEndAndTheResultsDialogShowsTheWrittenFolder() throws Exception {
        Path out = dir.resolve("results");
        Path saved = dir.resolve("ten.json");
        ExperimentConfig.defaults().withAll(java.util.Map.of("missions.path", "missions/ten",
                "uavs.count", "10", "simulation.speedup", "10", "output.folder", out.toString(),
                "collision.enabled", "true"))
                .save(saved);

        CompletableFuture<Void> done = ArduSimGui.launch(ExperimentConfig.defaults(), 0);
        ConfigDialog d = Edt.awaitWindow("the configuration dialog", WAIT, ConfigDialog.class);
        assertThat(Edt.call(() -> d.loadFrom(saved))).isTrue();
        assertThat(Edt.call(() -> d.fieldText("missions.path"))).isEqualTo("missions/ten");
        assertThat(Edt.call(() -> d.fieldText("simulation.speedup"))).isEqualTo("10");
        Edt.await("Start enabled in the dialog", WAIT, d::startEnabled);
        Edt.run(() -> ((JButton) ConfigDialogTest.find(d, "start")).doClick());

        ExperimentWindow w = ExperimentWindows.showing();
        assertThat(w).as("the experiment window").isNotNull();
        Edt.await("vehicles started and waiting for Start", RUN, () -> w.state() == ExperimentState.READY_FOR_TEST
                && w.button("start").isEnabled());
        assertThat(Edt.call(() -> w.button("setup").isVisible())).as("mission has no setup step").isFalse();
        assertThat(Edt.call(() -> w.button("stop").isEnabled())).isTrue();
        assertThat(Edt.call(() -> w.button("new").isEnabled())).isFalse();
        assertThat(Edt.call(w::statusText)).contains("READY_FOR_TEST");

        Edt.run(() -> w.button("start").doClick());
        try {
            Edt.await("the test running, UAVs in the air", RUN, () -> w.state() == ExperimentState.TEST_IN_PROGRESS
                    && w.statusText().contains("flying 10/10") && w.frame().map().snapshot().uavs().size() == 10);
        } catch (AssertionError e) {
            throw new AssertionError(e.getMessage() + "; status: " + Edt.call(w::statusText) + "; UAVs on the map: "
                    + Edt.call(() -> w.frame().map().snapshot().uavs().size()), e);
        }
        assertThat(Edt.call(() -> w.button("start").isEnabled())).isFalse();
        try {
            Edt.await("paths on the map", RUN, () -> w.frame().map().snapshot().flown().size() == 10
                    && w.frame().map().snapshot().flown().values().stream().allMatch(p -> p.size() > 10));
        } catch (AssertionError e) {
            throw new AssertionError(e.getMessage() + "; status: " + Edt.call(w::statusText) + "; paths: "
                    + Edt.call(() -> w.frame().map().snapshot().flown().values().stream().map(p -> p.size()).toList()),
                    e);
        }
        Edt.run(() -> w.frame().map().fitAll());
        write(capture(Edt.call(() -> w.frame().getRootPane())), "main-window.png");

        Edt.await("the results dialog with its plots", RUN, () -> w.resultsDialog() != null
                && w.resultsDialog().isShowing() && w.resultsDialog().plotsReady());
        ResultsDialog r = Edt.call(w::resultsDialog);
        assertThat(Edt.call(() -> w.result().outcome())).isEqualTo(Outcome.COMPLETED);
        Path folder = r.folder();
        assertThat(folder).startsWith(out).isDirectory();
        assertThat(folder.resolve("summary.json")).isRegularFile();
        assertThat(folder.resolve("report.txt")).isRegularFile();
        assertThat(Edt.call(r::reportText)).contains("10 of 10 UAVs completed");
        assertThat(Edt.call(() -> w.button("new").isEnabled())).isTrue();
        assertThat(Edt.call(() -> w.button("stop").isEnabled())).isFalse();
        Edt.run(() -> selectTab(r, 1));
        write(capture(Edt.call(r::getRootPane)), "results-dialog.png");

        Path copies = Files.createDirectories(dir.resolve("kept"));
        Edt.run(() -> r.saveInto(copies));
        Edt.await("the copy saved", WAIT, () -> r.savedTo() != null);
        assertThat(copies.resolve(folder.getFileName().toString()).resolve("summary.json")).isRegularFile();
        Edt.run(r::discard);
        Edt.await("the folder discarded", WAIT, r::discarded);
        assertThat(folder).doesNotExist();

        Edt.run(() -> w.button("exit").doClick());
        done.get(20, TimeUnit.SECONDS);
        assertThat(Edt.call(() -> w.frame().isDisplayable())).isFalse();
    }

    @Test
    @Timeout(60)
    void aBadMissionFileShowsItsReasonInADialogAndTheWindowStaysUsable() throws Exception {
        Path bad = dir.resolve("bad.waypoints");
        Files.writeString(bad, "QGC WPL 110\n0\t1\t0\t16\n");
        ExperimentConfig config = ExperimentConfig.defaults().withAll(java.util.Map.of("missions.path",
                bad.toString(), "output.folder", dir.resolve("results").toString()));
        CompletableFuture<Void> closed = new CompletableFuture<>();
        ExperimentWindow w = Edt.call(() -> {
            ExperimentWindow e = new ExperimentWindow(config, TileSource.disabled(), 0, c -> { }, () ->
                    closed.complete(null));
            e.start();
            return e;
        });
        Edt.await("the error dialog", WAIT, () -> errorMessage().isPresent());
        assertThat(Edt.call(ExperimentWindowTest::errorMessage).orElseThrow()).contains("bad.waypoints");
        Edt.run(() -> {
            for (Window x : Window.getWindows()) {
                if (x instanceof JDialog dlg && dlg.isShowing() && find(dlg, JOptionPane.class) != null) {
                    dlg.dispose();
                }
            }
        });
        assertThat(Edt.call(() -> w.frame().isShowing())).isTrue();
        assertThat(Edt.call(w::statusText)).contains("Could not run").contains("bad.waypoints");
        assertThat(Edt.call(() -> w.button("new").isEnabled())).isTrue();
        assertThat(Edt.call(() -> w.button("start").isEnabled())).isFalse();
        Edt.run(() -> w.button("exit").doClick());
        closed.get(10, TimeUnit.SECONDS);
    }

    private static Optional<String> errorMessage() {
        for (Window x : Window.getWindows()) {
            if (x instanceof JDialog dlg && dlg.isShowing()) {
                JOptionPane p = find(dlg, JOptionPane.class);
                if (p != null && p.getMessageType() == JOptionPane.ERROR_MESSAGE) {
                    return Optional.of(String.valueOf(p.getMessage()));
                }
            }
        }
        return Optional.empty();
    }

    private static <T> T find(Container c, Class<T> type) {
        for (Component k : c.getComponents()) {
            if (type.isInstance(k)) {
                return type.cast(k);
            }
            if (k instanceof Container kc) {
                T t = find(kc, type);
                if (t != null) {
                    return t;
                }
            }
        }
        return null;
    }

    private static void selectTab(ResultsDialog r, int index) {
        ((javax.swing.JTabbedPane) ConfigDialogTest.find(r, "results.tabs")).setSelectedIndex(index);
    }

    private static BufferedImage capture(JRootPane c) {
        return Edt.call(() -> {
            BufferedImage img = new BufferedImage(c.getWidth(), c.getHeight(), BufferedImage.TYPE_INT_RGB);
            Graphics2D g = img.createGraphics();
            c.paint(g);
            g.dispose();
            return img;
        });
    }

    private static void write(BufferedImage img, String name) throws Exception {
        Path d = Path.of(System.getProperty("ardusim.screenshots", "target/screenshots"));
        Files.createDirectories(d);
        ImageIO.write(img, "png", d.resolve(name).toFile());
    }
}
