/**
 * UAV-to-UAV communications.
 *
 * <p>Owns: the {@link org.ardusim.radio.Radio} API protocol code uses to broadcast and receive
 * datagrams; the channel models ({@link org.ardusim.radio.UnrestrictedChannel},
 * {@link org.ardusim.radio.FixedRangeChannel}, {@link org.ardusim.radio.Wifi80211aChannel});
 * the simulated shared medium ({@link org.ardusim.radio.SimulatedMedium}) with half duplex,
 * carrier sensing, optional 802.11 DCF, collision detection and bounded reception buffers, all
 * decided from timestamps on the experiment's {@link org.ardusim.time.ExperimentClock}; the UDP broadcast
 * implementation for real UAVs ({@link org.ardusim.radio.UdpRadio}); per-UAV and total
 * {@link org.ardusim.radio.RadioStats}.
 *
 * <p>May import: the JDK, SLF4J and {@code org.ardusim.time} only. It imports no other ArduSim
 * package: positions come through {@link org.ardusim.radio.PositionSource}, implemented by whoever
 * hosts the radios, and time from the experiment clock they hand over. Every wait (a sender's turn,
 * {@code receive(timeout)}, the delivery thread) is a condition made by that clock.
 *
 * <p>Threads: the simulated medium runs on its callers' threads under one lock and owns one
 * delivery thread ({@code radio-medium-delivery}, made by the clock) that wakes receivers when their frames end;
 * each {@link org.ardusim.radio.UdpRadio} owns one receiver thread ({@code udp-radio-<id>}). Both
 * are stopped (and joined) by {@code close()}.
 */
package org.ardusim.radio;
