package org.ardusim.mavlink;

/**
 * A MAVLink message value. Implementations are records (one file each, in {@code messages}) whose
 * {@link #encode} writes every field, base then extensions, in wire order.
 */
public interface MavlinkMessage {
    /** The message's definition (id, name, lengths, CRC_EXTRA). */
    MessageDef def();

    /** Writes the whole payload (all {@link MessageDef#maxLength()} bytes) in wire order. */
    void encode(PayloadWriter w);
}
