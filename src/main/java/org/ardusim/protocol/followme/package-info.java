/**
 * The {@code followme} protocol: a master flies a route and broadcasts its position; the others take off safely
 * into a formation around it and keep it, turning with the master's heading. docs/protocols.md describes
 * options and result files.
 *
 * <p>May import: the protocol SPI and its {@code formation} helpers, {@code copter}, {@code radio},
 * {@code mission} (geodesy), Gson, SLF4J and the JDK. Never vehicle, sitl, link, experiment, java.net or Swing.
 */
package org.ardusim.protocol.followme;
