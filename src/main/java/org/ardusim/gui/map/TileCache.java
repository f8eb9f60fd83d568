package org.ardusim.gui.map;

import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.net.HttpURLConnection;
import java.net.URI;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.Future;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.ThreadPoolExecutor;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import javax.imageio.ImageIO;
import org.ardusim.plot.TileKey;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Map tiles for the event thread, never blocking it: {@link #get(TileKey)} answers from memory at once and, on a
 * miss, queues a load (disk cache first, then the tile server) on a small pool of daemon threads (2, as the
 * OpenStreetMap tile usage policy asks); when the load ends, the {@code onLoaded} callback runs (on the loading
 * thread: the map just calls {@code repaint()}). {@link #retainOnly(Set)} cancels loads of tiles scrolled away.
 *
 * <p>Disk cache: one PNG a tile under {@link TileSource#serverCacheDir()}, written atomically; tiles older than
 * {@value #MAX_AGE_DAYS} days are fetched again when the server is reachable.
 *
 * <p>When the server cannot be reached, tiles are not asked for again for {@value #OFFLINE_BACKOFF_S} s (the map
 * shows its grid meanwhile); a tile the server refuses is not asked for again in this session. No failure is
 * ever shown as a dialog: it is logged once at INFO.
 *
 * <p>Threads: the pool is owned by this cache and stopped by {@link #close()}.
 */
public final class TileCache implements AutoCloseable {
    static final int OFFLINE_BACKOFF_S = 30;
    /** Cached tiles older than this are fetched again (the old one is shown until the new one arrives). */
    static final int MAX_AGE_DAYS = 30;
    private static final Logger LOG = LoggerFactory.getLogger(TileCache.class);
    private static final int MEMORY_TILES = 768;
    private static final AtomicInteger POOL_NUMBER = new AtomicInteger();

    private final TileSource source;
    private final Runnable onLoaded;
    private final ThreadPoolExecutor pool;
    private final Map<TileKey, BufferedImage> memory = new LinkedHashMap<>(256, 0.75f, true) {
        @Override
        protected boolean removeEldestEntry(Map.Entry<TileKey, BufferedImage> eldest) {
            return size() > MEMORY_TILES;
        }
    };
    private final Map<TileKey, Future<?>> pending = new ConcurrentHashMap<>();
    private final Set<TileKey> refused = ConcurrentHashMap.newKeySet();
    private final AtomicLong offlineUntilNanos = new AtomicLong(System.nanoTime() - 1);
    private final AtomicLong networkFetches = new AtomicLong();
    private final AtomicLong diskHits = new AtomicLong();
    private volatile boolean offlineLogged;

    /**
     * @param source   where tiles come from (must be enabled)
     * @param onLoaded called after each tile arrives in memory, from a loading thread
     */
    public TileCache(TileSource source, Runnable onLoaded) {
        if (!source.enabled()) {
            throw new IllegalArgumentException("tiles are disabled in this source");
        }
        this.source = source;
        this.onLoaded = onLoaded;
        int n = POOL_NUMBER.incrementAndGet();
        AtomicInteger t = new AtomicInteger();
        pool = new ThreadPoolExecutor(2, 2, 30, TimeUnit.SECONDS, new LinkedBlockingQueue<>(), r -> {
            Thread th = new Thread(r, "map-tiles-" + n + "-" + t.incrementAndGet());
            th.setDaemon(true);
            return th;
        });
        pool.allowCoreThreadTimeOut(true);
    }

    public TileSource source() {
        return source;
    }

    /** The tile if in memory, else null after queueing its load (once). Event thread. */
    public BufferedImage get(TileKey key) {
        BufferedImage img;
        synchronized (memory) {
            img = memory.get(key);
        }
        if (img != null || refused.contains(key) || pending.containsKey(key) || pool.isShutdown()) {
            return img;
        }
        pending.computeIfAbsent(key, k -> pool.submit(() -> load(k)));
        return null;
    }

    /** Cancels the loads of every tile not in {@code visible} (scrolled or zoomed away). */
    public void retainOnly(Set<TileKey> visible) {
        for (Iterator<Map.Entry<TileKey, Future<?>>> it = pending.entrySet().iterator(); it.hasNext(); ) {
            Map.Entry<TileKey, Future<?>> e = it.next();
            if (!visible.contains(e.getKey())) {
                e.getValue().cancel(true);
                it.remove();
            }
        }
        pool.purge();
    }

    /** Whether the server was unreachable recently (the grid is what the user sees). */
    public boolean offline() {
        return System.nanoTime() - offlineUntilNanos.get() < 0;
    }

    /** Tiles fetched from the server so far. */
    public long networkFetches() {
        return networkFetches.get();
    }

    /** Tiles read from the disk cache so far. */
    public long diskHits() {
        return diskHits.get();
    }

    /** Tile loads queued or running. */
    public int pendingLoads() {
        return pending.size();
    }

    /** Drops the tiles held in memory (the disk cache stays). */
    public void clearMemory() {
        synchronized (memory) {
            memory.clear();
        }
    }

    @Override
    public void close() {
        pool.shutdownNow();
        pending.clear();
    }

    Path file(TileKey k) {
        return source.folder().file(k);
    }

    private void load(TileKey key) {
        try {
            BufferedImage img = readDisk(key);
            if (img != null && stale(key) && !offline()) {
                BufferedImage fresh = fetch(key); // refresh an old tile; keep the old one if that fails
                img = fresh != null ? fresh : img;
            } else if (img == null && !offline()) {
                img = fetch(key);
            }
            if (img != null) {
                synchronized (memory) {
                    memory.put(key, img);
                }
                onLoaded.run();
            }
        } catch (RuntimeException e) {
            LOG.warn("map tile {} failed: {}", key, e.toString());
        } finally {
            pending.remove(key);
        }
    }

    /** Whether the cached file of a tile is older than {@value #MAX_AGE_DAYS} days (then fetched again). */
    private boolean stale(TileKey key) {
        try {
            long age = System.currentTimeMillis() - Files.getLastModifiedTime(file(key)).toMillis();
            return age > TimeUnit.DAYS.toMillis(MAX_AGE_DAYS);
        } catch (IOException e) {
            return false;
        }
    }

    private BufferedImage readDisk(TileKey key) {
        BufferedImage img = source.folder().read(key);
        if (img != null) {
            diskHits.incrementAndGet();
        }
        return img;
    }

    private BufferedImage fetch(TileKey key) {
        String url = source.url(key.z(), key.x(), key.y());
        HttpURLConnection c = null;
        try {
            c = (HttpURLConnection) URI.create(url).toURL().openConnection();
            c.setConnectTimeout(4000);
            c.setReadTimeout(8000);
            c.setRequestProperty("User-Agent", source.userAgent());
            int status = c.getResponseCode();
            if (status != 200) {
                refused.add(key);
                LOG.info("map tile {} refused by the server: HTTP {}", url, status);
                return null;
            }
            byte[] bytes;
            try (InputStream in = c.getInputStream()) {
                bytes = in.readAllBytes();
            }
            networkFetches.incrementAndGet();
            BufferedImage img = ImageIO.read(new ByteArrayInputStream(bytes));
            if (img == null) {
                refused.add(key);
                return null;
            }
            store(key, bytes);
            offlineLogged = false;
            return img;
        } catch (IOException e) {
            if (Thread.currentThread().isInterrupted()) {
                return null;
            }
            offlineUntilNanos.set(System.nanoTime() + TimeUnit.SECONDS.toNanos(OFFLINE_BACKOFF_S));
            if (!offlineLogged) {
                offlineLogged = true;
                LOG.info("map tiles unreachable ({}); drawing the grid, retrying in {} s", e.toString(),
                        OFFLINE_BACKOFF_S);
            }
            return null;
        } finally {
            if (c != null) {
                c.disconnect();
            }
        }
    }

    private void store(TileKey key, byte[] bytes) {
        Path f = file(key);
        try {
            Files.createDirectories(f.getParent());
            Path tmp = Files.createTempFile(f.getParent(), "tile", ".tmp");
            Files.write(tmp, bytes);
            Files.move(tmp, f, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
        } catch (IOException e) {
            LOG.debug("cannot cache tile {}: {}", f, e.toString());
        }
    }
}
