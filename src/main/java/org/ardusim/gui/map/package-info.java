/**
 * The map component {@link org.ardusim.gui.map.MapView} and what it draws: immutable snapshots
 * ({@link org.ardusim.gui.map.MapSnapshot}, {@link org.ardusim.gui.map.UavSnapshot},
 * {@link org.ardusim.gui.map.PathTrack}) pulled from a {@link org.ardusim.gui.map.MapSource} at most 10 times a
 * second; OpenStreetMap tiles through a bounded, cancellable loader with a disk cache
 * ({@link org.ardusim.gui.map.TileCache}) or a metric grid when offline; the rendering quality levels; and the
 * protocols' drawings (the SPI's {@link org.ardusim.protocol.MapDrawing}, in WGS84 degrees, projected here). The
 * drawing itself (grid, tiles, paths, icons, scale bar) is {@link org.ardusim.plot.MapPainter}'s, shared with the
 * results pictures; this package adds the live snapshots, the cached path layer, tile loading and the mouse.
 *
 * <p>May import: {@code experiment.config} (rendering quality), {@code mission} (missions, geodesy),
 * {@code protocol.MapDrawing}, {@code plot} (the painter, viewport, palette, tile keys and disk cache),
 * Swing/AWT, SLF4J. Threads: the event thread paints; the tile cache owns two daemon loader threads.
 */
package org.ardusim.gui.map;
