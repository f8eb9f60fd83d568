package org.ardusim.plot;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Objects;
import java.util.Optional;
import javax.imageio.ImageIO;

/**
 * The disk cache of one tile server's map tiles: one PNG a tile, {@code <dir>/<z>/<x>/<y>.png}, where {@code dir}
 * is {@code <cache folder>/<host>-<hash of the URL template>} so that tiles of different servers never mix. The
 * GUI's tile loader fills it; the results pictures only read it, so a headless run never touches the network.
 *
 * @param dir         this server's folder
 * @param attribution what must be shown wherever these tiles are ({@code © OpenStreetMap contributors})
 */
public record TileFolder(Path dir, String attribution) {
    /** The standard OpenStreetMap tile server. */
    public static final String OSM_TEMPLATE = "https://tile.openstreetmap.org/{z}/{x}/{y}.png";
    /** Required by the OpenStreetMap tile usage policy wherever its tiles are shown. */
    public static final String OSM_ATTRIBUTION = "© OpenStreetMap contributors";
    /** The system property (else environment variable {@link #ENVIRONMENT}) choosing the tiles. */
    public static final String PROPERTY = "ardusim.tiles";
    public static final String ENVIRONMENT = "ARDUSIM_TILES";

    public TileFolder {
        Objects.requireNonNull(dir, "dir");
        Objects.requireNonNull(attribution, "attribution");
    }

    /** The folder of the server of {@code urlTemplate} inside the cache folder {@code cacheDir}. */
    public static TileFolder of(String urlTemplate, Path cacheDir) {
        String key = Integer.toHexString(urlTemplate.hashCode());
        String host = urlTemplate.replaceFirst("^[a-zA-Z]+://", "").replaceFirst("[/:].*$", "")
                .replaceAll("[^A-Za-z0-9.-]", "_");
        return new TileFolder(cacheDir.resolve(host + "-" + key), attributionOf(urlTemplate));
    }

    /**
     * The tiles configured for this process: {@code -Dardusim.tiles} (else {@code ARDUSIM_TILES}) unset means
     * OpenStreetMap, {@code off} or {@code none} means no tiles (empty), anything else is a URL template; cached
     * under {@link #defaultCacheDir()}.
     */
    public static Optional<TileFolder> fromEnvironment() {
        return configuredTemplate().map(t -> of(t, defaultCacheDir()));
    }

    /** The URL template configured (see {@link #fromEnvironment()}); empty when tiles are off. */
    public static Optional<String> configuredTemplate() {
        String v = System.getProperty(PROPERTY, System.getenv(ENVIRONMENT));
        if (v == null || v.isBlank()) {
            return Optional.of(OSM_TEMPLATE);
        }
        String t = v.trim();
        if (t.equalsIgnoreCase("off") || t.equalsIgnoreCase("none")) {
            return Optional.empty();
        }
        return Optional.of(t);
    }

    /** The attribution of a template's tiles: OpenStreetMap's for its servers, else none known. */
    public static String attributionOf(String urlTemplate) {
        return urlTemplate.contains("openstreetmap.org") ? OSM_ATTRIBUTION : "";
    }

    /** The file of one tile. */
    public Path file(TileKey k) {
        return dir.resolve(Integer.toString(k.z())).resolve(Integer.toString(k.x())).resolve(k.y() + ".png");
    }

    /** Whether the tile is on disk. */
    public boolean has(TileKey k) {
        return Files.isRegularFile(file(k));
    }

    /** The tile read from disk, or null when it is not there or does not decode. */
    public BufferedImage read(TileKey k) {
        Path f = file(k);
        if (!Files.isRegularFile(f)) {
            return null;
        }
        try {
            return ImageIO.read(f.toFile());
        } catch (IOException e) {
            return null;
        }
    }

    /**
     * {@code $XDG_CACHE_HOME/ardusim/tiles}, {@code ~/Library/Caches/ArduSim/tiles},
     * {@code %LOCALAPPDATA%\ArduSim\tiles} or {@code ~/.cache/ardusim/tiles}.
     */
    public static Path defaultCacheDir() {
        String os = System.getProperty("os.name", "").toLowerCase(Locale.ROOT);
        String home = System.getProperty("user.home", ".");
        if (os.contains("win")) {
            String local = System.getenv("LOCALAPPDATA");
            return Path.of(local != null ? local : home, "ArduSim", "tiles");
        }
        if (os.contains("mac")) {
            return Path.of(home, "Library", "Caches", "ArduSim", "tiles");
        }
        String xdg = System.getenv("XDG_CACHE_HOME");
        return (xdg != null && !xdg.isBlank() ? Path.of(xdg) : Path.of(home, ".cache")).resolve("ardusim")
                .resolve("tiles");
    }
}
