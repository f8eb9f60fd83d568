package org.ardusim.protocol.followme;

import java.nio.ByteBuffer;
import java.util.Optional;

/**
 * What every UAV broadcasts during the setup (the safe take-off), a few times a second until its test starts:
 * where it is in its take-off. 18 bytes, big-endian: the {@link Wire} header (magic 'F', version, type 16), the
 * status, the sender's swarm index, the swarm size and the sender's wave (unsigned 16 bits each), seq, and the
 * take-off plan's fingerprint ({@link FollowMeProtocol} ignores messages of a UAV whose plan differs from its own:
 * other options or ground positions). Its type byte and length differ from the {@link MasterMessage}'s.
 */
record SetupMessage(Status status, int senderIndex, int uavCount, int wave, int seq, int planId) {
    /** Where a UAV is in its take-off. */
    enum Status { WAITING, TAKING_OFF, IN_SLOT, FAILED }

    static final int BYTES = Wire.HEADER_BYTES + 1 + 2 + 2 + 2 + 4 + 4;

    byte[] encode() {
        ByteBuffer b = Wire.header(BYTES, Wire.TYPE_SETUP);
        b.put((byte) status.ordinal()).putShort((short) senderIndex).putShort((short) uavCount)
                .putShort((short) wave).putInt(seq).putInt(planId);
        return b.array();
    }

    /** The message in {@code frame}, empty when the frame is not one (a master message, another protocol's). */
    static Optional<SetupMessage> decode(byte[] frame) {
        if (!Wire.is(frame, BYTES, Wire.TYPE_SETUP)) {
            return Optional.empty();
        }
        ByteBuffer b = Wire.body(frame);
        int s = b.get();
        if (s < 0 || s >= Status.values().length) {
            return Optional.empty();
        }
        return Optional.of(new SetupMessage(Status.values()[s], Short.toUnsignedInt(b.getShort()),
                Short.toUnsignedInt(b.getShort()), Short.toUnsignedInt(b.getShort()), b.getInt(), b.getInt()));
    }
}
