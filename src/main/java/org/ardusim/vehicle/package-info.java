/**
 * The embedded virtual multicopter: an ArduCopter-compatible MAVLink vehicle fleet (modes, arming, parameters,
 * missions, telemetry) over a multicopter dynamics model, stepped by one shared physics loop with one selector thread
 * for the network. May import only {@code org.ardusim.mavlink}, the JDK and SLF4J. See docs/vehicle.md.
 */
package org.ardusim.vehicle;
