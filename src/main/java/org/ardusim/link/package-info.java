/**
 * Byte transports that carry MAVLink between a Controller and a flight controller, and the event loops
 * that drive them.
 *
 * <p>Owns: {@link org.ardusim.link.Link} (the transport seam),
 * {@link org.ardusim.link.EventLoop} (a single-threaded executor with timers: every link's state changes
 * only on its loop), {@link org.ardusim.link.NioLoop} (one selector thread serving many TCP links),
 * {@link org.ardusim.link.TcpClientLink} (reconnecting TCP client), {@link org.ardusim.link.InMemoryLink}
 * (a connected pair for tests, like Netty's EmbeddedChannel), {@link org.ardusim.link.SerialLink} (a serial port
 * with jSerialComm: a reader and a writer thread of its own, bytes posted to a loop) and {@link org.ardusim.link.ManualLoop}
 * (a fake-clock loop for deterministic tests and lockstep runs).
 *
 * <p>May import: {@code org.ardusim.mavlink} and {@code org.ardusim.time} only (and the JDK, slf4j, jSerialComm for
 * the serial port). Knows nothing of MAVLink semantics: it moves bytes. A loop's timers run on the experiment clock
 * its owner gives it ({@link org.ardusim.link.EventLoop#clock()}).
 */
package org.ardusim.link;
