package org.ardusim.gui.map;

import org.ardusim.plot.Viewport;

import org.ardusim.protocol.MapDrawing;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.awt.geom.Point2D;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.time.Duration;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import javax.swing.JFrame;
import org.ardusim.experiment.config.RenderingQuality;
import org.ardusim.gui.Edt;
import org.ardusim.gui.RequiresDisplay;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;

@ExtendWith(RequiresDisplay.class)
class MapViewTest {
    private static final Duration WAIT = Duration.ofSeconds(10);
    private LatestSnapshot source;
    private MapView map;
    private JFrame frame;

    @BeforeEach
    void showMap() throws Exception {
        MapSnapshot scene = TestScenes.tenUavsFlying(Path.of("missions/ten"));
        source = new LatestSnapshot(scene);
        Edt.run(() -> {
            map = new MapView(source, TileSource.disabled());
            frame = new JFrame("map test");
            frame.getContentPane().add(map);
            map.setPreferredSize(new java.awt.Dimension(800, 600));
            frame.pack();
            frame.setVisible(true);
        });
        Edt.await("the map on screen", WAIT, () -> map.isShowing() && map.getWidth() > 0);
    }

    @AfterEach
    void close() {
        Edt.run(() -> map.dispose());
        Edt.disposeAll();
    }

    @Test
    void fitAllShowsEveryUavAndEveryPlannedWaypoint() {
        Edt.run(() -> {
            map.setViewport(new Viewport(50_000, 50_000, 5)); // far away
            map.fitAll();
        });
        Viewport v = Edt.call(map::viewport);
        int w = Edt.call(map::getWidth);
        int h = Edt.call(map::getHeight);
        MapSnapshot s = source.latest();
        for (UavSnapshot u : s.uavs()) {
            assertThat(v.screenX(u.eastM(), w)).as("UAV %d x", u.id()).isBetween(0.0, (double) w);
            assertThat(v.screenY(u.northM(), h)).as("UAV %d y", u.id()).isBetween(0.0, (double) h);
        }
        for (PlannedPath p : s.planned()) {
            for (int i = 0; i < p.path().size(); i++) {
                assertThat(v.screenX(p.path().eastM(i), w)).isBetween(0.0, (double) w);
                assertThat(v.screenY(p.path().northM(i), h)).isBetween(0.0, (double) h);
            }
        }
    }

    @Test
    void mouseWheelZoomsAroundTheCursorKeepingThePointUnderItInPlace() {
        int x = 230;
        int y = 170;
        Point2D.Double before = Edt.call(() -> map.toLocal(x, y));
        double ppmBefore = Edt.call(() -> map.viewport().pixelsPerMetre());
        Edt.run(() -> map.dispatchEvent(new MouseWheelEvent(map, MouseEvent.MOUSE_WHEEL, System.currentTimeMillis(),
                0, x, y, 0, false, MouseWheelEvent.WHEEL_UNIT_SCROLL, 3, -2)));
        Point2D.Double after = Edt.call(() -> map.toLocal(x, y));
        double ppmAfter = Edt.call(() -> map.viewport().pixelsPerMetre());
        assertThat(ppmAfter).as("zoomed in").isGreaterThan(ppmBefore * 1.4);
        assertThat(after.x).isCloseTo(before.x, within(1e-6));
        assertThat(after.y).isCloseTo(before.y, within(1e-6));

        Edt.run(() -> map.dispatchEvent(new MouseWheelEvent(map, MouseEvent.MOUSE_WHEEL, System.currentTimeMillis(),
                0, x, y, 0, false, MouseWheelEvent.WHEEL_UNIT_SCROLL, 3, 3)));
        Point2D.Double out = Edt.call(() -> map.toLocal(x, y));
        assertThat(Edt.call(() -> map.viewport().pixelsPerMetre())).as("zoomed out").isLessThan(ppmAfter);
        assertThat(out.x).isCloseTo(before.x, within(1e-6));
        assertThat(out.y).isCloseTo(before.y, within(1e-6));
    }

    @Test
    void draggingPansTheMapWithTheMouse() {
        Point2D.Double grabbed = Edt.call(() -> map.toLocal(400, 300));
        Edt.run(() -> {
            long t = System.currentTimeMillis();
            map.dispatchEvent(new MouseEvent(map, MouseEvent.MOUSE_PRESSED, t, MouseEvent.BUTTON1_DOWN_MASK, 400, 300,
                    1, false, MouseEvent.BUTTON1));
            map.dispatchEvent(new MouseEvent(map, MouseEvent.MOUSE_DRAGGED, t + 10, MouseEvent.BUTTON1_DOWN_MASK, 430,
                    320, 0, false, MouseEvent.NOBUTTON));
            map.dispatchEvent(new MouseEvent(map, MouseEvent.MOUSE_DRAGGED, t + 20, MouseEvent.BUTTON1_DOWN_MASK, 470,
                    345, 0, false, MouseEvent.NOBUTTON));
            map.dispatchEvent(new MouseEvent(map, MouseEvent.MOUSE_RELEASED, t + 30, 0, 470, 345, 1, false,
                    MouseEvent.BUTTON1));
        });
        Point2D.Double nowThere = Edt.call(() -> map.toLocal(470, 345));
        assertThat(nowThere.x).isCloseTo(grabbed.x, within(1e-6));
        assertThat(nowThere.y).isCloseTo(grabbed.y, within(1e-6));
    }

    @Test
    void offlineTheMetricGridIsDrawnAndTheMapIsNeverBlank() {
        source.publish(MapSnapshot.empty(TestScenes.HOME).withVersion(2));
        Edt.await("the empty snapshot pulled by the refresh timer", WAIT, () -> map.snapshot().uavs().isEmpty());
        BufferedImage img = Edt.call(() -> render(map, 400, 300, RenderingQuality.RQ3));
        assertThat(Edt.call(map::tilesDrawnLastPaint)).isFalse();
        Set<Integer> colours = new HashSet<>();
        int gridPixels = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                int rgb = img.getRGB(x, y) & 0xFFFFFF;
                colours.add(rgb);
                if (rgb != 0xF3F4F1) {
                    gridPixels++;
                }
            }
        }
        assertThat(colours).as("distinct colours").hasSizeGreaterThan(2);
        assertThat(gridPixels).as("pixels off the background").isGreaterThan(400 * 2);
    }

    @Test
    void theRefreshTimerPullsNewSnapshotsAndRepaintsFromThem() {
        MapSnapshot s = source.latest();
        MapSnapshot moved = new MapSnapshot(s.version() + 1, s.origin(), List.of(new UavSnapshot(7, 39.48, -0.35,
                123, 456, 33, 5, 90, "GUIDED", 50, "", false)), s.planned(), Map.of(), s.wind(), 0, List.of());
        source.publish(moved);
        Edt.await("the new snapshot on the map", WAIT, () -> map.snapshot().version() == moved.version());
        assertThat(Edt.call(() -> map.snapshot().uavs().get(0).eastM())).isEqualTo(123);
    }

    @Test
    void everyRenderingQualityLevelSetsItsHints() {
        for (RenderingQuality q : RenderingQuality.values()) {
            BufferedImage img = new BufferedImage(200, 150, BufferedImage.TYPE_INT_RGB);
            Graphics2D g = img.createGraphics();
            Edt.run(() -> {
                map.setRenderingQuality(q);
                map.paintMap(g, 200, 150);
            });
            boolean text = q.compareTo(RenderingQuality.RQ2) >= 0;
            boolean lines = q.compareTo(RenderingQuality.RQ3) >= 0;
            assertThat(g.getRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING)).as(q.name())
                    .isEqualTo(text ? RenderingHints.VALUE_TEXT_ANTIALIAS_ON : RenderingHints.VALUE_TEXT_ANTIALIAS_OFF);
            assertThat(g.getRenderingHint(RenderingHints.KEY_ANTIALIASING)).as(q.name())
                    .isEqualTo(lines ? RenderingHints.VALUE_ANTIALIAS_ON : RenderingHints.VALUE_ANTIALIAS_OFF);
            assertThat(g.getRenderingHint(RenderingHints.KEY_STROKE_CONTROL)).as(q.name())
                    .isEqualTo(lines ? RenderingHints.VALUE_STROKE_PURE : RenderingHints.VALUE_STROKE_NORMALIZE);
            assertThat(g.getRenderingHint(RenderingHints.KEY_ALPHA_INTERPOLATION)).as(q.name())
                    .isEqualTo(q == RenderingQuality.RQ4 ? RenderingHints.VALUE_ALPHA_INTERPOLATION_QUALITY
                            : RenderingHints.VALUE_ALPHA_INTERPOLATION_SPEED);
            g.dispose();
        }
    }

    @Test
    void fiveHundredUavsWithLongPathsPaintWithoutError() {
        source.publish(TestScenes.manyUavs(500, 2000).withVersion(99));
        Edt.await("the 500 UAVs", WAIT, () -> map.snapshot().uavs().size() == 500);
        Edt.run(map::fitAll);
        BufferedImage img = Edt.call(() -> render(map, 800, 600, RenderingQuality.RQ4));
        assertThat(img.getRGB(400, 300)).isNotNull();
        assertThat(Edt.call(map::lastPaintNanos)).isPositive();
    }

    @Test
    void protocolDrawingsPaintWhereTheirCoordinatesAreAndAFailingOneIsSkipped() {
        MapSnapshot s = source.latest();
        org.ardusim.mission.geo.LocalFrame f = new org.ardusim.mission.geo.LocalFrame(s.origin());
        org.ardusim.mission.geo.GeoPoint a = f.toGeo(0, 0, 0);
        org.ardusim.mission.geo.GeoPoint b = f.toGeo(0, 50, 0);
        MapDrawing failing = canvas -> {
            throw new IllegalStateException("boom");
        };
        MapDrawing edge = canvas -> {
            canvas.line(a.latDeg(), a.lonDeg(), b.latDeg(), b.lonDeg(), 0xFF00FF, 4f);
            canvas.text(a.latDeg(), a.lonDeg(), "slot 1", 0x000000);
        };
        source.publish(new MapSnapshot(s.version() + 5, s.origin(), List.of(), List.of(), Map.of(), s.wind(), 0,
                List.of(failing, edge)));
        Edt.await("the drawings", WAIT, () -> map.snapshot().drawings().size() == 2);
        Edt.run(() -> map.setViewport(new Viewport(25, 25, 4)));
        BufferedImage img = Edt.call(() -> render(map, 400, 400, RenderingQuality.RQ1));
        // the line from local (0, 0) to (0, 50) runs through screen x 100 at 4 px/m around (25, 25)
        assertThat(img.getRGB(100, 200) & 0xFFFFFF).isEqualTo(0xFF00FF);
    }

    static BufferedImage render(MapView map, int w, int h, RenderingQuality q) {
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        map.setRenderingQuality(q);
        map.paintMap(g, w, h);
        g.dispose();
        return img;
    }
}
