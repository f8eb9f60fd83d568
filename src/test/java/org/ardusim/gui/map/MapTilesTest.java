package org.ardusim.gui.map;

import org.ardusim.plot.Viewport;

import static org.assertj.core.api.Assertions.assertThat;

import com.sun.net.httpserver.HttpServer;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.ardusim.experiment.config.RenderingQuality;
import org.ardusim.gui.Edt;
import org.ardusim.gui.RequiresDisplay;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;

/** The map with tiles from a loopback server: drawn under the paths, with the attribution. */
@ExtendWith(RequiresDisplay.class)
class MapTilesTest {
    @TempDir
    Path cacheDir;

    @Test
    void tilesFromTheServerAreDrawnWithTheAttribution() throws Exception {
        List<String> requests = new CopyOnWriteArrayList<>();
        HttpServer server = TileCacheTest.startServer(requests, new CopyOnWriteArrayList<>());
        MapView map = Edt.call(() -> new MapView(LatestSnapshot.around(TestScenes.HOME),
                TileSource.of(TileCacheTest.template(server), "© test tiles", cacheDir)));
        try {
            Edt.run(() -> map.setViewport(new Viewport(0, 0, 1)));
            Edt.call(() -> MapViewTest.render(map, 300, 200, RenderingQuality.RQ2)); // asks for the tiles
            Edt.await("tiles loaded", Duration.ofSeconds(10),
                    () -> map.tileCache().orElseThrow().pendingLoads() == 0 && !requests.isEmpty());
            BufferedImage img = Edt.call(() -> MapViewTest.render(map, 300, 200, RenderingQuality.RQ2));
            assertThat(Edt.call(map::tilesDrawnLastPaint)).isTrue();
            int washed = img.getRGB(150, 60) & 0xFFFFFF;
            assertThat((washed & 0xFF)).as("blue of the tile under a light wash").isGreaterThan(washed >> 16 & 0xFF);
            int fetched = requests.size();
            Edt.call(() -> MapViewTest.render(map, 300, 200, RenderingQuality.RQ2));
            assertThat(requests).as("repaint asks for nothing new").hasSize(fetched);
        } finally {
            Edt.run(map::dispose);
            server.stop(0);
        }
    }
}
