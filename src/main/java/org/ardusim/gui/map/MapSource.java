package org.ardusim.gui.map;

/**
 * Where the map (and the UAV table) get what to draw: the seam between the GUI and the live experiment.
 * {@link #latest()} is called on the event thread at a bounded rate (at most 10 Hz) and must return at once,
 * without locks held by simulation threads: return the last published immutable snapshot
 * ({@link LatestSnapshot} does exactly that).
 */
@FunctionalInterface
public interface MapSource {

    /** The most recent snapshot; never null. */
    MapSnapshot latest();
}
