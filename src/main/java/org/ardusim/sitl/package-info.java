/**
 * Launcher for real ArduPilot SITL processes, one {@code arducopter} per UAV: binary location
 * ({@link org.ardusim.sitl.SitlBinary}), command lines and port plans ({@link org.ardusim.sitl.SitlCommandLine}),
 * and process lifecycle ({@link org.ardusim.sitl.SitlLauncher}: own working directories on a RAM disk when
 * available, output captured to log files, every child killed on close, on error and on JVM shutdown, no
 * temp files left). The Controller then connects to each instance over TCP exactly as to an embedded vehicle.
 *
 * <p>May import: {@code org.ardusim.link}, {@code org.ardusim.mavlink}. Never {@code vehicle}.
 */
package org.ardusim.sitl;
