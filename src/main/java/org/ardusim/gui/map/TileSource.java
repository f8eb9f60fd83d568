package org.ardusim.gui.map;

import java.nio.file.Path;
import java.util.Objects;
import java.util.Optional;
import org.ardusim.plot.TileFolder;

/**
 * Where map tiles come from: a URL template with {@code {z}}, {@code {x}} and {@code {y}} (the slippy-map
 * scheme of OpenStreetMap), the attribution to show, the HTTP user agent, and the disk cache folder; or
 * {@link #disabled()} (the map then draws its metric grid only).
 *
 * <p>{@link #fromEnvironment()} reads the system property {@code ardusim.tiles} (or else the environment
 * variable {@code ARDUSIM_TILES}): unset means OpenStreetMap, {@code off} disables tiles, anything else is a
 * URL template. Tests use {@link #disabled()} or a loopback server.
 */
public record TileSource(Optional<String> urlTemplate, String attribution, String userAgent, Path cacheDir) {
    /** The standard OpenStreetMap tile server. */
    public static final String OSM_TEMPLATE = TileFolder.OSM_TEMPLATE;
    /** Required by the OpenStreetMap tile usage policy wherever its tiles are shown. */
    public static final String OSM_ATTRIBUTION = TileFolder.OSM_ATTRIBUTION;
    private static final String USER_AGENT = "ArduSim/0.1 (multi-UAV simulator)";

    public TileSource {
        Objects.requireNonNull(urlTemplate, "urlTemplate");
        Objects.requireNonNull(attribution, "attribution");
        Objects.requireNonNull(userAgent, "userAgent");
        Objects.requireNonNull(cacheDir, "cacheDir");
        urlTemplate.ifPresent(t -> {
            if (!t.contains("{z}") || !t.contains("{x}") || !t.contains("{y}")) {
                throw new IllegalArgumentException("a tile URL template needs {z}, {x} and {y}: " + t);
            }
        });
    }

    /** No tiles: the grid only. */
    public static TileSource disabled() {
        return new TileSource(Optional.empty(), "", USER_AGENT, defaultCacheDir());
    }

    /** OpenStreetMap's tiles, cached under the user's cache folder. */
    public static TileSource openStreetMap() {
        return new TileSource(Optional.of(OSM_TEMPLATE), OSM_ATTRIBUTION, USER_AGENT, defaultCacheDir());
    }

    /** Tiles from a template (e.g. a loopback test server), cached in {@code cacheDir}. */
    public static TileSource of(String urlTemplate, String attribution, Path cacheDir) {
        return new TileSource(Optional.of(urlTemplate), attribution, USER_AGENT, cacheDir);
    }

    /** As configured by {@code -Dardusim.tiles=off|URL-template} or {@code ARDUSIM_TILES}; OSM by default. */
    public static TileSource fromEnvironment() {
        return TileFolder.configuredTemplate().map(t -> new TileSource(Optional.of(t), TileFolder.attributionOf(t),
                USER_AGENT, defaultCacheDir())).orElseGet(TileSource::disabled);
    }

    public boolean enabled() {
        return urlTemplate.isPresent();
    }

    /** The URL of one tile. */
    public String url(int z, int x, int y) {
        return urlTemplate.orElseThrow(() -> new IllegalStateException("tiles are disabled"))
                .replace("{z}", Integer.toString(z)).replace("{x}", Integer.toString(x))
                .replace("{y}", Integer.toString(y));
    }

    /** The cache folder of this template: tiles of different servers never mix. */
    public Path serverCacheDir() {
        return folder().dir();
    }

    /** The disk cache of this template's tiles (the headless results pictures read it too). */
    public TileFolder folder() {
        return new TileFolder(TileFolder.of(urlTemplate.orElse("none"), cacheDir).dir(), attribution);
    }

    /** The cache folder shared by every tile server (see {@link TileFolder#defaultCacheDir()}). */
    public static Path defaultCacheDir() {
        return TileFolder.defaultCacheDir();
    }
}
