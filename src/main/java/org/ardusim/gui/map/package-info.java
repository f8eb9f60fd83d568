/**
 * The map component {@link org.ardusim.gui.map.MapView} and what it draws: immutable snapshots
 * ({@link org.ardusim.gui.map.MapSnapshot}, {@link org.ardusim.gui.map.UavSnapshot},
 * {@link org.ardusim.gui.map.PathTrack}) pulled from a {@link org.ardusim.gui.map.MapSource} at most 10 times a
 * second; OpenStreetMap tiles through a bounded, cancellable loader with a disk cache
 * ({@link org.ardusim.gui.map.TileCache}) or a metric grid when offline; the rendering quality levels; and the
 * protocols' drawings (the SPI's {@link org.ardusim.protocol.MapDrawing}, in WGS84 degrees, projected here).
 *
 * <p>May import: {@code experiment.config} (rendering quality), {@code mission} (missions, geodesy),
 * {@code protocol.MapDrawing},
 * Swing/AWT, SLF4J. Threads: the event thread paints; the tile cache owns two daemon loader threads.
 */
package org.ardusim.gui.map;
