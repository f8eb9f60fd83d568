package org.ardusim.gui.map;

import org.ardusim.plot.UavPalette;
import org.ardusim.plot.Viewport;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.util.List;
import java.util.Map;
import org.ardusim.experiment.config.RenderingQuality;
import org.junit.jupiter.api.Test;

/** The cached path layer: appended points are drawn incrementally, anything else redraws the layer whole. */
class PathLayerTest {

    @Test
    void growingPathsAreDrawnIncrementallyAndAZoomRedrawsWhole() throws Exception {
        PathRecorder rec = new PathRecorder(0);
        rec.add(0, 0);
        rec.add(10, 0);
        LatestSnapshot src = new LatestSnapshot(snapshot(1, rec));
        MapView map = new MapView(src, TileSource.disabled());
        map.setViewport(new Viewport(0, 0, 4));
        MapViewTest.render(map, 200, 200, RenderingQuality.RQ3);
        assertThat(map.fullPathRedraws()).isEqualTo(1);

        rec.add(10, 10);
        src.publish(snapshot(2, rec));
        map.pull();
        BufferedImage img = MapViewTest.render(map, 200, 200, RenderingQuality.RQ3);
        assertThat(map.fullPathRedraws()).as("appended points drawn on the cached layer").isEqualTo(1);
        // the new segment (10,0)→(10,10) is at screen x = 100 + 40 = 140, y from 100 to 60
        assertThat(img.getRGB(140, 80) & 0xFFFFFF).isEqualTo(UavPalette.color(0).getRGB() & 0xFFFFFF);

        map.setViewport(new Viewport(0, 0, 5));
        MapViewTest.render(map, 200, 200, RenderingQuality.RQ3);
        assertThat(map.fullPathRedraws()).as("zoom redraws the layer").isEqualTo(2);

        PathRecorder other = new PathRecorder(0);
        other.add(-5, -5);
        other.add(-5, 5);
        src.publish(snapshot(3, other));
        map.pull();
        MapViewTest.render(map, 200, 200, RenderingQuality.RQ3);
        assertThat(map.fullPathRedraws()).as("a replaced path redraws the layer").isEqualTo(3);
        map.dispose();
    }

    private static MapSnapshot snapshot(long version, PathRecorder rec) {
        return new MapSnapshot(version, TestScenes.HOME, List.of(), List.of(), Map.of(0, rec.track()),
                MapSnapshot.Wind.CALM, 0, List.of());
    }

    @Test
    void aRecorderHandsOutImmutablePrefixes() {
        PathRecorder rec = new PathRecorder(1);
        rec.add(0, 0);
        assertThat(rec.add(0.5, 0)).as("closer than the minimum step").isFalse();
        rec.add(2, 0);
        PathTrack before = rec.track();
        for (int i = 0; i < 200; i++) {
            rec.add(3 + i, 0);
        }
        assertThat(before.size()).isEqualTo(2);
        assertThat(before.eastM(1)).isEqualTo(2);
        assertThat(rec.track().size()).isEqualTo(202);
        assertThat(before.maxEastM()).as("a view's bounding box is its own").isEqualTo(2);
        assertThat(rec.track().maxEastM()).isEqualTo(202);
        assertThat(rec.track().minNorthM()).isZero();
    }

    @Test
    void thePaletteKeepsNeighbouringIdsApart() {
        for (int id = 0; id < 500; id++) {
            var a = UavPalette.color(id);
            var b = UavPalette.color(id + 1);
            int d = Math.abs(a.getRed() - b.getRed()) + Math.abs(a.getGreen() - b.getGreen())
                    + Math.abs(a.getBlue() - b.getBlue());
            assertThat(d).as("colours of %d and %d", id, id + 1).isGreaterThan(60);
        }
    }
}
