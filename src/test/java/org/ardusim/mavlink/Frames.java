package org.ardusim.mavlink;

/** Hand-built frames for tests that need what our encoder never produces (odd flags, odd lengths). */
final class Frames {
    private Frames() {
    }

    /** A MAVLink 2 frame with the given incompatibility flags and payload (sent as is, not truncated). */
    static byte[] v2(int msgId, int crcExtra, int incompatFlags, int seq, byte[] payload) {
        int len = payload.length;
        boolean signed = (incompatFlags & MavlinkParser.IFLAG_SIGNED) != 0;
        byte[] f = new byte[12 + len + (signed ? 13 : 0)];
        f[0] = (byte) MavlinkParser.STX_V2;
        f[1] = (byte) len;
        f[2] = (byte) incompatFlags;
        f[3] = 0;
        f[4] = (byte) seq;
        f[5] = 1;
        f[6] = 1;
        f[7] = (byte) msgId;
        f[8] = (byte) (msgId >>> 8);
        f[9] = (byte) (msgId >>> 16);
        System.arraycopy(payload, 0, f, 10, len);
        int crc = Crc.accumulate(f, 1, 9 + len, Crc.INITIAL);
        crc = Crc.accumulate(crcExtra, crc);
        f[10 + len] = (byte) crc;
        f[11 + len] = (byte) (crc >>> 8);
        for (int i = 12 + len; i < f.length; i++) {
            f[i] = (byte) (0xA0 + i); // a signature we do not verify
        }
        return f;
    }

    /** Concatenates frames and other bytes into one stream. */
    static byte[] concat(byte[]... parts) {
        int n = 0;
        for (byte[] p : parts) {
            n += p.length;
        }
        byte[] out = new byte[n];
        int off = 0;
        for (byte[] p : parts) {
            System.arraycopy(p, 0, out, off, p.length);
            off += p.length;
        }
        return out;
    }
}
