/**
 * MAVLink 1 and 2 codec: framing, CRC-16/MCRF4XX with CRC_EXTRA, payload readers and writers, message
 * definitions and the registry of the messages ArduSim speaks, plus the MAVLink and ArduCopter constants
 * ({@link org.ardusim.mavlink.MavCmd}, {@link org.ardusim.mavlink.MavResult},
 * {@link org.ardusim.mavlink.CopterMode}, ...).
 *
 * <p>Owns: {@link org.ardusim.mavlink.MavlinkParser} (finds frames in a byte stream: MAVLink 1 and 2,
 * resynchronisation after garbage, checksum, signed frames accepted with the signature skipped, frames with unknown
 * incompatibility flags dropped, counters of good and bad frames), {@link org.ardusim.mavlink.MavlinkEncoder}
 * (MAVLink 2 with trailing-zero truncation, MAVLink 1 for peers that only speak it),
 * {@link org.ardusim.mavlink.MessageDef} (wire order, lengths and CRC_EXTRA derived from the XML field list) and
 * {@link org.ardusim.mavlink.MessageRegistry}. Parsing and encoding allocate nothing per frame: buffers, the
 * delivered {@link org.ardusim.mavlink.MavlinkFrame} and the payload reader and writer are reused, so a parser or
 * an encoder belongs to one thread (a link's reader, a sender).
 *
 * <p>Imports: the JDK and SLF4J only, nothing of ArduSim. Everything else that speaks MAVLink (link, copter,
 * vehicle, sitl) builds on this package.
 */
package org.ardusim.mavlink;
