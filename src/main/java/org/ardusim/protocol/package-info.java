/**
 * The protocol SPI: {@link org.ardusim.protocol.Protocol} (found by {@link java.util.ServiceLoader}, see
 * {@link org.ardusim.protocol.Protocols}), the per-UAV {@link org.ardusim.protocol.UavContext}, the experiment
 * {@link org.ardusim.protocol.Clock}, {@link org.ardusim.protocol.ProtocolThreads} (the owner of protocol
 * threads), start positions and optional map drawing; the built-in protocols live in sub-packages, one each
 * ({@code mission}). docs/protocols.md walks through writing one.
 *
 * <p>May import: {@code copter} (the Copter API, not the Controller's link), {@code radio} (the Radio API),
 * {@code mission}, {@code mavlink} constants, Gson, SLF4J and the JDK. Never {@code vehicle}, {@code sitl},
 * {@code link}, {@code experiment}, {@code gui}, {@code cli}, {@code java.net} or Swing (LayeringTest): that is
 * what lets the same protocol run on a real multicopter.
 */
package org.ardusim.protocol;
