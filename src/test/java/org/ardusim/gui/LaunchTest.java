package org.ardusim.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Robot;
import java.awt.Window;
import java.awt.event.InputEvent;
import java.awt.geom.Point2D;
import java.time.Duration;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import javax.swing.JButton;
import org.ardusim.experiment.config.ExperimentConfig;
import org.ardusim.gui.map.MapView;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;

/** The entry point, driven with real input events (java.awt.Robot) on the display. */
@ExtendWith(RequiresDisplay.class)
class LaunchTest {
    private static final Duration WAIT = Duration.ofSeconds(15);
    @org.junit.jupiter.api.io.TempDir
    java.nio.file.Path out;

    @AfterEach
    void close() {
        Edt.disposeAll();
    }

    private static ConfigDialog openConfigDialog() {
        Edt.await("the configuration dialog", WAIT, () -> {
            for (Window w : Window.getWindows()) {
                if (w instanceof ConfigDialog d && d.isShowing()) {
                    return true;
                }
            }
            return false;
        });
        return Edt.call(() -> {
            for (Window w : Window.getWindows()) {
                if (w instanceof ConfigDialog d && d.isShowing()) {
                    return d;
                }
            }
            throw new AssertionError("gone");
        });
    }

    @Test
    void launchShowsTheDialogAndStartHandsOverTheConfiguration() throws Exception {
        CompletableFuture<ExperimentConfig> started = new CompletableFuture<>();
        ArduSimGui.launch(ExperimentConfig.defaults().with("uavs.count", "6"), started::complete);
        ConfigDialog d = openConfigDialog();
        assertThat(Edt.call(() -> d.fieldText("uavs.count"))).isEqualTo("6");
        JButton start = Edt.call(() -> (JButton) ConfigDialogTest.find(d, "start"));
        Edt.await("Start shown and enabled", WAIT, () -> start.isShowing() && start.isEnabled());
        Robot robot = new Robot();
        robot.setAutoDelay(20);
        var p = Edt.call(() -> {
            var loc = start.getLocationOnScreen();
            return new java.awt.Point(loc.x + start.getWidth() / 2, loc.y + start.getHeight() / 2);
        });
        robot.waitForIdle();
        // a click that lands before the window takes input (no window manager under Xvfb) is lost: click again
        for (int attempt = 0; attempt < 3 && !started.isDone(); attempt++) {
            robot.mouseMove(p.x, p.y);
            robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
            robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
            robot.waitForIdle();
            try {
                started.get(5, TimeUnit.SECONDS);
            } catch (java.util.concurrent.TimeoutException e) {
                // not handed over yet
            }
        }
        assertThat(started.get(15, TimeUnit.SECONDS).uavs().count()).isEqualTo(6);
    }

    @Test
    void theDefaultLaunchOpensTheMapWindowWhereARealWheelZoomsAroundTheCursor() throws Exception {
        var done = ArduSimGui.launch(ExperimentConfig.defaults().with("missions.path", "missions/ten")
                .with("output.folder", out.toString()), 0);
        ConfigDialog d = openConfigDialog();
        Edt.run(() -> ((JButton) ConfigDialogTest.find(d, "start")).doClick());
        Edt.await("the map window", WAIT, () -> {
            for (Window w : Window.getWindows()) {
                if (w instanceof MapWindow mw && mw.isShowing() && mw.map().getWidth() > 0
                        && mw.map().snapshot().planned().size() == 10) {
                    return true;
                }
            }
            return false;
        });
        MapView map = Edt.call(() -> {
            for (Window w : Window.getWindows()) {
                if (w instanceof MapWindow mw && mw.isShowing()) {
                    return mw.map();
                }
            }
            throw new AssertionError("gone");
        });
        int x = 200;
        int y = 180;
        Point2D.Double before = Edt.call(() -> map.toLocal(x, y));
        double ppm = Edt.call(() -> map.viewport().pixelsPerMetre());
        java.awt.Point screen = Edt.call(() -> {
            var loc = map.getLocationOnScreen();
            return new java.awt.Point(loc.x + x, loc.y + y);
        });
        Robot robot = new Robot();
        robot.setAutoDelay(20);
        robot.mouseMove(screen.x, screen.y);
        robot.waitForIdle();
        robot.mouseWheel(-1);
        robot.waitForIdle();
        Edt.await("zoomed in by the wheel", WAIT, () -> map.viewport().pixelsPerMetre() > ppm * 1.1);
        Point2D.Double after = Edt.call(() -> map.toLocal(x, y));
        assertThat(after.distance(before)).as("metres the point under the cursor moved")
                .isLessThan(1.5 / Edt.call(() -> map.viewport().pixelsPerMetre()));
        Edt.run(() -> {
            for (Window w : Window.getWindows()) {
                ExperimentWindow.of(w).ifPresent(ExperimentWindow::exit);
            }
        });
        done.get(30, TimeUnit.SECONDS);   // Exit stopped the run (it waited for Start) and every thread
    }
}
