/**
 * The {@code loadtest} protocol (the paper's section 4): every UAV flies the same straight path, overlapped,
 * broadcasting synthetic traffic; the time at which each UAV passes every mark is compared with a single-UAV
 * reference to measure the lag the load causes. docs/protocols.md describes options and result files.
 *
 * <p>May import: the protocol SPI, {@code copter}, {@code radio}, {@code mission} (geodesy), Gson, SLF4J and the
 * JDK (java.lang.management for the resource samples). Never vehicle, sitl, link, experiment, java.net or Swing.
 */
package org.ardusim.protocol.loadtest;
