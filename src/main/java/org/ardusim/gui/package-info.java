/**
 * The Swing interface (FlatLaf): the entry point {@link org.ardusim.gui.ArduSimGui}, the configuration dialog
 * ({@link org.ardusim.gui.ConfigDialog}, built from the configuration keys and validated by them), the UAV status
 * table, the log pane fed by a Logback appender, the map window, and the PC companion's window
 * ({@link org.ardusim.gui.CompanionWindow}: real UAVs heard by a station, on the same map; its rules and texts,
 * shared with the headless console, in {@link org.ardusim.experiment.remote.CompanionRules}); the map itself is in
 * {@code gui.map}.
 * Everything here runs on the Swing event thread; the simulation is seen only through immutable snapshots
 * ({@link org.ardusim.gui.map.MapSource}), never called from Swing, and never calls Swing.
 *
 * <p>May import: {@code experiment} (configuration, lifecycle, listener; {@code experiment.remote}, the control
 * channel's station, for the companion window), {@code mission} (files, geodesy),
 * Swing/AWT, FlatLaf, JFreeChart, SLF4J, Logback (the log appender). Not vehicle, copter, link or radio
 * internals: the runner wiring adapts those into the snapshot records. Nothing imports {@code gui}.
 */
package org.ardusim.gui;
