/**
 * UAV-to-UAV communications.
 *
 * <p>Owns: the {@link org.ardusim.radio.Radio} API protocol code uses to broadcast and receive
 * datagrams; the channel models ({@link org.ardusim.radio.UnrestrictedChannel},
 * {@link org.ardusim.radio.FixedRangeChannel}, {@link org.ardusim.radio.Wifi80211aChannel});
 * the simulated shared medium ({@link org.ardusim.radio.SimulatedMedium}) with half duplex,
 * carrier sensing, optional 802.11 DCF, collision detection and bounded reception buffers, all
 * decided from timestamps on an injected {@link org.ardusim.radio.RadioClock}; the UDP broadcast
 * implementation for real UAVs ({@link org.ardusim.radio.UdpRadio}); per-UAV and total
 * {@link org.ardusim.radio.RadioStats}.
 *
 * <p>May import: the JDK and SLF4J only. It imports no other ArduSim package: positions come
 * through {@link org.ardusim.radio.PositionSource} and time through
 * {@link org.ardusim.radio.RadioClock}, both implemented by whoever hosts the radios.
 *
 * <p>Threads: the simulated medium runs on its callers' threads under one lock and owns one
 * delivery thread ({@code radio-medium-delivery}) that wakes receivers when their frames end;
 * each {@link org.ardusim.radio.UdpRadio} owns one receiver thread ({@code udp-radio-<id>}). Both
 * are stopped (and joined) by {@code close()}.
 */
package org.ardusim.radio;
