package org.ardusim.protocol.followme;

import java.nio.ByteBuffer;
import java.util.Optional;

/**
 * What the master broadcasts: its position, heading and velocity ({@code POSITION}), or that it is landing
 * ({@code LAND}). 59 bytes, big-endian: magic 'F', type, seq, lat, lon, altitude, heading, velocity north/east.
 */
record MasterMessage(Type type, int seq, double latDeg, double lonDeg, double altitudeRelM, double headingDeg,
        double velocityNorthMps, double velocityEastMps) {
    enum Type { POSITION, LAND }

    private static final byte MAGIC = 'F';

    byte[] encode() {
        ByteBuffer b = ByteBuffer.allocate(2 + 4 + 6 * 8);
        b.put(MAGIC).put((byte) type.ordinal()).putInt(seq).putDouble(latDeg).putDouble(lonDeg)
                .putDouble(altitudeRelM).putDouble(headingDeg).putDouble(velocityNorthMps).putDouble(velocityEastMps);
        return b.array();
    }

    /** The message in {@code frame}, empty when the frame is not one (another protocol's traffic). */
    static Optional<MasterMessage> decode(byte[] frame) {
        if (frame.length != 2 + 4 + 6 * 8 || frame[0] != MAGIC || frame[1] < 0 || frame[1] > 1) {
            return Optional.empty();
        }
        ByteBuffer b = ByteBuffer.wrap(frame, 2, frame.length - 2);
        Type t = Type.values()[frame[1]];
        return Optional.of(new MasterMessage(t, b.getInt(), b.getDouble(), b.getDouble(), b.getDouble(),
                b.getDouble(), b.getDouble(), b.getDouble()));
    }
}
