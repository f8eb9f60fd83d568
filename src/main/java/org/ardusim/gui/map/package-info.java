/**
 * The map component {@link org.ardusim.gui.map.MapView} and what it draws: immutable snapshots
 * ({@link org.ardusim.gui.map.MapSnapshot}, {@link org.ardusim.gui.map.UavSnapshot},
 * {@link org.ardusim.gui.map.PathTrack}) pulled from a {@link org.ardusim.gui.map.MapSource} at most 10 times a
 * second; OpenStreetMap tiles through a bounded, cancellable loader with a disk cache
 * ({@link org.ardusim.gui.map.TileCache}) or a metric grid when offline; the rendering quality levels; and the
 * protocol drawing seam ({@link org.ardusim.gui.map.MapDrawing}, {@link org.ardusim.gui.map.MapPen}, free of
 * AWT types so the protocol SPI can expose them).
 *
 * <p>May import: {@code experiment.config} (rendering quality), {@code mission} (missions, geodesy),
 * Swing/AWT, SLF4J. Threads: the event thread paints; the tile cache owns two daemon loader threads.
 */
package org.ardusim.gui.map;
