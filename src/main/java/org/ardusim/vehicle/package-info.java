/**
 * The embedded virtual multicopter: an ArduCopter-compatible MAVLink vehicle fleet (modes, arming, parameters,
 * missions, telemetry) over a multicopter dynamics model, stepped by one shared physics loop with one selector thread
 * for the network; the loop runs on the experiment clock it is given and lowers that clock's rate when it cannot keep
 * up ({@code PhysicsPacer}). May import only {@code org.ardusim.mavlink}, {@code org.ardusim.time}, the JDK and SLF4J.
 * See docs/vehicle.md.
 */
package org.ardusim.vehicle;
