package org.ardusim.radio;

/**
 * The 7-byte header ArduSim puts in front of every UDP payload: magic {@code 0xA5 0x52}, version
 * {@code 1}, sender UAV id as a 32-bit big-endian integer. Datagrams without it are foreign.
 */
final class UdpFrame {

    static final byte MAGIC_0 = (byte) 0xA5;
    static final byte MAGIC_1 = (byte) 0x52;
    static final byte VERSION = 1;
    static final int HEADER_BYTES = 7;
    /** Returned by {@link #senderOf} for a datagram that is not ours. */
    static final int FOREIGN = -1;

    private UdpFrame() {}

    static byte[] encode(int senderId, byte[] payload) {
        byte[] out = new byte[HEADER_BYTES + payload.length];
        out[0] = MAGIC_0;
        out[1] = MAGIC_1;
        out[2] = VERSION;
        out[3] = (byte) (senderId >>> 24);
        out[4] = (byte) (senderId >>> 16);
        out[5] = (byte) (senderId >>> 8);
        out[6] = (byte) senderId;
        System.arraycopy(payload, 0, out, HEADER_BYTES, payload.length);
        return out;
    }

    /** The sender id of an ArduSim datagram, or {@link #FOREIGN}. */
    static int senderOf(byte[] data, int offset, int length) {
        if (length < HEADER_BYTES || data[offset] != MAGIC_0 || data[offset + 1] != MAGIC_1
                || data[offset + 2] != VERSION) {
            return FOREIGN;
        }
        int id = ((data[offset + 3] & 0xff) << 24) | ((data[offset + 4] & 0xff) << 16)
                | ((data[offset + 5] & 0xff) << 8) | (data[offset + 6] & 0xff);
        return id < 0 ? FOREIGN : id;
    }
}
