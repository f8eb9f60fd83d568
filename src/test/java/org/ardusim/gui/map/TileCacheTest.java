package org.ardusim.gui.map;

import org.ardusim.plot.TileKey;

import static org.assertj.core.api.Assertions.assertThat;

import com.sun.net.httpserver.HttpServer;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.Semaphore;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Tile loading against a loopback HTTP server the test starts (no other host is ever contacted). */
class TileCacheTest {
    static final int TILE_COLOUR = 0x3366CC;
    private HttpServer server;
    private final List<String> requests = new CopyOnWriteArrayList<>();
    private final List<String> userAgents = new CopyOnWriteArrayList<>();
    @TempDir
    Path cacheDir;

    @BeforeEach
    void startTileServer() throws IOException {
        server = startServer(requests, userAgents);
    }

    @AfterEach
    void stop() {
        server.stop(0);
    }

    /** A loopback server answering every {@code /z/x/y.png} with a 256×256 PNG of one colour. */
    static HttpServer startServer(List<String> requests, List<String> userAgents) throws IOException {
        byte[] png = png();
        HttpServer s = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
        s.createContext("/", ex -> {
            requests.add(ex.getRequestURI().getPath());
            userAgents.add(ex.getRequestHeaders().getFirst("User-Agent"));
            if (!ex.getRequestURI().getPath().endsWith(".png")) {
                ex.sendResponseHeaders(404, -1);
            } else {
                ex.getResponseHeaders().add("Content-Type", "image/png");
                ex.sendResponseHeaders(200, png.length);
                ex.getResponseBody().write(png);
            }
            ex.close();
        });
        s.start();
        return s;
    }

    static String template(HttpServer s) {
        return "http://127.0.0.1:" + s.getAddress().getPort() + "/{z}/{x}/{y}.png";
    }

    private static byte[] png() throws IOException {
        BufferedImage img = new BufferedImage(256, 256, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        g.setColor(new Color(TILE_COLOUR));
        g.fillRect(0, 0, 256, 256);
        g.dispose();
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ImageIO.write(img, "png", out);
        return out.toByteArray();
    }

    @Test
    void aTileIsFetchedOnceThenServedFromTheDiskCache() throws Exception {
        TileSource src = TileSource.of(template(server), "test tiles", cacheDir);
        TileKey key = new TileKey(15, 16352, 12420);
        Semaphore loaded = new Semaphore(0);
        try (TileCache first = new TileCache(src, loaded::release)) {
            assertThat(first.get(key)).as("nothing in memory at first: never blocks").isNull();
            assertThat(loaded.tryAcquire(10, TimeUnit.SECONDS)).as("tile loaded").isTrue();
            BufferedImage img = first.get(key);
            assertThat(img).isNotNull();
            assertThat(img.getRGB(10, 10) & 0xFFFFFF).isEqualTo(TILE_COLOUR);
            assertThat(first.networkFetches()).isEqualTo(1);
            assertThat(Files.isRegularFile(first.file(key))).as("written to the disk cache").isTrue();
        }
        assertThat(requests).containsExactly("/15/16352/12420.png");
        assertThat(userAgents.get(0)).startsWith("ArduSim/");

        try (TileCache second = new TileCache(src, loaded::release)) {
            assertThat(second.get(key)).isNull();
            assertThat(loaded.tryAcquire(10, TimeUnit.SECONDS)).isTrue();
            assertThat(second.get(key)).isNotNull();
            assertThat(second.diskHits()).isEqualTo(1);
            assertThat(second.networkFetches()).isZero();
        }
        assertThat(requests).as("the server was asked only once").hasSize(1);
    }

    @Test
    void aStaleCachedTileIsFetchedAgain() throws Exception {
        TileSource src = TileSource.of(template(server), "test tiles", cacheDir);
        TileKey key = new TileKey(10, 511, 388);
        Semaphore loaded = new Semaphore(0);
        Path file;
        try (TileCache first = new TileCache(src, loaded::release)) {
            first.get(key);
            assertThat(loaded.tryAcquire(10, TimeUnit.SECONDS)).isTrue();
            file = first.file(key);
        }
        Files.setLastModifiedTime(file, java.nio.file.attribute.FileTime.fromMillis(
                System.currentTimeMillis() - TimeUnit.DAYS.toMillis(TileCache.MAX_AGE_DAYS + 1)));
        try (TileCache second = new TileCache(src, loaded::release)) {
            second.get(key);
            assertThat(loaded.tryAcquire(10, TimeUnit.SECONDS)).isTrue();
            assertThat(second.networkFetches()).isEqualTo(1);
        }
        assertThat(requests).hasSize(2);
        assertThat(Files.getLastModifiedTime(file).toMillis())
                .isGreaterThan(System.currentTimeMillis() - TimeUnit.DAYS.toMillis(1));
    }

    @Test
    void anUnreachableServerMeansOfflineWithoutErrors() throws Exception {
        int closedPort;
        try (ServerSocket s = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            closedPort = s.getLocalPort();
        }
        TileSource src = TileSource.of("http://127.0.0.1:" + closedPort + "/{z}/{x}/{y}.png", "x", cacheDir);
        try (TileCache cache = new TileCache(src, () -> { })) {
            assertThat(cache.get(new TileKey(3, 1, 1))).isNull();
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
            while (!cache.offline() && System.nanoTime() < deadline) {
                Thread.sleep(5); // polling the condition
            }
            assertThat(cache.offline()).isTrue();
            assertThat(cache.get(new TileKey(3, 1, 1))).isNull();
        }
    }

    @Test
    void scrolledAwayTilesAreCancelled() throws Exception {
        // a server that never answers: loads stay pending until cancelled
        HttpServer slow = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
        Semaphore release = new Semaphore(0);
        slow.createContext("/", ex -> {
            try {
                release.tryAcquire(20, TimeUnit.SECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            ex.sendResponseHeaders(404, -1);
            ex.close();
        });
        slow.setExecutor(java.util.concurrent.Executors.newCachedThreadPool());
        slow.start();
        try (TileCache cache = new TileCache(TileSource.of(template(slow), "x", cacheDir), () -> { })) {
            for (int x = 0; x < 8; x++) {
                cache.get(new TileKey(4, x, 3));
            }
            assertThat(cache.pendingLoads()).isEqualTo(8);
            cache.retainOnly(java.util.Set.of(new TileKey(4, 0, 3)));
            assertThat(cache.pendingLoads()).isEqualTo(1);
        } finally {
            release.release(100);
            slow.stop(0);
        }
    }

    @Test
    void tileMathRoundTrips() {
        int z = 15;
        double x = TileKey.tileX(-0.346, z);
        double y = TileKey.tileY(39.482, z);
        assertThat(TileKey.lonDeg((int) x, z)).isLessThanOrEqualTo(-0.346);
        assertThat(TileKey.lonDeg((int) x + 1, z)).isGreaterThan(-0.346);
        assertThat(TileKey.latDeg((int) y, z)).isGreaterThanOrEqualTo(39.482);
        assertThat(TileKey.latDeg((int) y + 1, z)).isLessThan(39.482);
    }
}
