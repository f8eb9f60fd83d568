/**
 * The {@code mbcap} protocol: beacon-based collision avoidance between UAVs flying their own missions. Beacons
 * carry each UAV's predicted positions; on a predicted conflict the UAVs agree by priority who stands still
 * (and moves aside if it is in the way) and who passes. docs/protocols.md describes options and results.
 *
 * <p>May import: the protocol SPI, {@code copter}, {@code radio}, {@code mission}, Gson, SLF4J and the JDK.
 * Never vehicle, sitl, link, experiment, java.net or Swing.
 */
package org.ardusim.protocol.mbcap;
