/**
 * The Swing interface (FlatLaf): the entry point {@link org.ardusim.gui.ArduSimGui}, the configuration dialog
 * ({@link org.ardusim.gui.ConfigDialog}, built from the configuration keys and validated by them), the UAV status
 * table, the log pane fed by a Logback appender, and the map window; the map itself is in {@code gui.map}.
 * Everything here runs on the Swing event thread; the simulation is seen only through immutable snapshots
 * ({@link org.ardusim.gui.map.MapSource}), never called from Swing, and never calls Swing.
 *
 * <p>May import: {@code experiment} (configuration, lifecycle, listener), {@code mission} (files, geodesy),
 * Swing/AWT, FlatLaf, JFreeChart, SLF4J, Logback (the log appender). Not vehicle, copter, link or radio
 * internals: the runner wiring adapts those into the snapshot records. Nothing imports {@code gui}.
 */
package org.ardusim.gui;
