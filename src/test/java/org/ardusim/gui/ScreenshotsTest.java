package org.ardusim.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Dialog;
import java.awt.Dimension;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import javax.imageio.ImageIO;
import javax.swing.JComponent;
import javax.swing.JFrame;
import javax.swing.JTabbedPane;
import org.ardusim.experiment.config.ExperimentConfig;
import org.ardusim.experiment.config.RenderingQuality;
import org.ardusim.gui.map.LatestSnapshot;
import org.ardusim.gui.map.MapSnapshot;
import org.ardusim.gui.map.MapView;
import org.ardusim.gui.map.TestScenes;
import org.ardusim.gui.map.TileSource;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;

/**
 * Screenshots of real windows, written to {@code target/screenshots/} (or the folder of the system property
 * {@code ardusim.screenshots}); refresh {@code docs/images/} by running
 * {@code xvfb-run -a mvn -o test -Dtest=ScreenshotsTest} and copying them there.
 */
@ExtendWith(RequiresDisplay.class)
class ScreenshotsTest {
    private static final Duration WAIT = Duration.ofSeconds(10);

    @AfterEach
    void close() {
        Edt.disposeAll();
    }

    private static Path out(String name) throws Exception {
        Path dir = Path.of(System.getProperty("ardusim.screenshots", "target/screenshots"));
        Files.createDirectories(dir);
        return dir.resolve(name);
    }

    private static BufferedImage capture(JComponent c) {
        return Edt.call(() -> {
            BufferedImage img = new BufferedImage(c.getWidth(), c.getHeight(), BufferedImage.TYPE_INT_RGB);
            Graphics2D g = img.createGraphics();
            c.paint(g);
            g.dispose();
            return img;
        });
    }

    private static void write(BufferedImage img, String name) throws Exception {
        Path p = out(name);
        ImageIO.write(img, "png", p.toFile());
        assertThat(Files.size(p)).isPositive();
    }

    @Test
    void mapWithTenUavsAndTheirPaths() throws Exception {
        MapSnapshot scene = TestScenes.tenUavsFlying(Path.of("missions/ten"));
        MapView map = Edt.call(() -> {
            MapView m = new MapView(new LatestSnapshot(scene), TileSource.disabled());
            m.setRenderingQuality(RenderingQuality.RQ4);
            m.setPreferredSize(new Dimension(1100, 720));
            JFrame f = new JFrame("map");
            f.getContentPane().add(m);
            f.pack();
            f.setVisible(true);
            return m;
        });
        Edt.await("map showing", WAIT, () -> map.isShowing() && map.getWidth() == 1100);
        Edt.run(map::fitAll);
        BufferedImage img = capture(map);
        write(img, "map-10-uavs.png");
        Edt.run(map::dispose);
    }

    @Test
    void mapWindowWithTableAndLog() throws Exception {
        MapSnapshot scene = TestScenes.tenUavsFlying(Path.of("missions/ten"));
        ExperimentConfig config = ExperimentConfig.defaults().with("uavs.count", "10");
        MapWindow w = Edt.call(() -> {
            MapWindow mw = new MapWindow(config, TileSource.disabled());
            mw.setSource(new LatestSnapshot(scene));
            mw.setSize(1400, 800);
            mw.setVisible(true);
            return mw;
        });
        Edt.await("window showing", WAIT, () -> w.map().isShowing() && w.map().getWidth() > 0);
        Edt.await("table filled", WAIT, () -> w.status().table().getRowCount() == 10);
        Edt.run(() -> w.map().fitAll());
        write(capture(w.getRootPane()), "map-window.png");
    }

    @Test
    void configurationDialogPages() throws Exception {
        ExperimentConfig config = ExperimentConfig.defaults().withAll(java.util.Map.of("uavs.count", "10",
                "missions.path", "missions/ten", "wind.speedMps", "6", "wind.directionDeg", "250"));
        ConfigDialog d = Edt.call(() -> {
            ConfigDialog dialog = new ConfigDialog(null, config, TileSource.disabled());
            dialog.setModalityType(Dialog.ModalityType.MODELESS);
            dialog.setSize(1000, 680);
            dialog.setVisible(true);
            return dialog;
        });
        Edt.await("dialog showing", WAIT, d::isShowing);
        Edt.await("missions previewed", WAIT, () -> d.previewMap().snapshot().planned().size() == 10);
        JTabbedPane tabs = Edt.call(() -> (JTabbedPane) ConfigDialogTest.find(d, "pages"));
        Edt.run(() -> tabs.setSelectedIndex(1));
        Edt.await("missions page laid out", WAIT, () -> d.previewMap().isShowing() && d.previewMap().getWidth() > 0);
        Edt.run(() -> d.previewMap().fitAll());
        write(capture(d.getRootPane()), "config-dialog-missions.png");

        Edt.run(() -> {
            tabs.setSelectedIndex(0);
            d.setFieldText("uavs.flightSpeedMps", "80");
        });
        write(capture(d.getRootPane()), "config-dialog.png");

        Edt.run(() -> {
            d.setFieldText("uavs.flightSpeedMps", "10");
            tabs.setSelectedIndex(5);
        });
        write(capture(d.getRootPane()), "config-dialog-wind.png");

        Edt.run(() -> tabs.setSelectedIndex(2));
        write(capture(d.getRootPane()), "config-dialog-protocol.png");
    }

    @Test
    void companionWindowWithFourUavsOneSilent() throws Exception {
        var config = LoopbackUav.loopbackConfig();
        var uavs = new java.util.ArrayList<LoopbackUav>();
        try (var station = new org.ardusim.experiment.remote.CompanionStation(config)) {
            double[][] at = {{39.48262, -0.34620}, {39.48290, -0.34575}, {39.48241, -0.34561}, {39.48275, -0.34660}};
            int[] ids = {3, 7, 12, 21};
            for (int i = 0; i < ids.length; i++) {
                uavs.add(new LoopbackUav(ids[i], config, at[i][0], at[i][1]));
            }
            CompanionWindow w = Edt.call(() -> {
                CompanionWindow cw = new CompanionWindow(station, "192.168.1.255:14651", TileSource.disabled(),
                        () -> { });
                cw.setSize(1400, 700);
                cw.setVisible(true);
                return cw;
            });
            Edt.await("four UAVs in the table", WAIT, () -> w.model().getRowCount() == 4);
            uavs.get(3).close();
            Edt.await("UAV 21 silent", Duration.ofSeconds(20), () -> w.model().silent(w.model().rowOf(21)));
            Edt.await("Setup all enabled", WAIT, () -> ((javax.swing.JButton) ConfigDialogTest.find(
                    w.getContentPane(), "setupAll")).isEnabled());
            Edt.run(() -> ((javax.swing.JButton) ConfigDialogTest.find(w.getContentPane(), "setupAll")).doClick());
            Edt.await("SETUP acknowledged", WAIT, () -> w.statusText().equals("SETUP: acknowledged by 3 of 3"));
            Edt.await("the swarm READY_TO_START, Start all enabled", WAIT, () -> ((javax.swing.JButton)
                    ConfigDialogTest.find(w.getContentPane(), "startAll")).isEnabled());
            Edt.run(() -> {
                w.selectUav(7);
                w.map().fitAll();
            });
            Edt.await("map drawn with the UAVs", WAIT, () -> w.map().snapshot().uavs().size() == 4);
            Edt.run(() -> w.map().fitAll());
            write(capture(w.getRootPane()), "companion.png");
        } finally {
            for (LoopbackUav u : uavs) {
                u.close();
            }
        }
    }
}
