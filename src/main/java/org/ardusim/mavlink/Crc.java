package org.ardusim.mavlink;


/**
 * CRC-16/MCRF4XX (the X.25 variant MAVLink uses): polynomial 0x1021 reflected, initial 0xFFFF, no final XOR.
 * Arrays are checksummed eight bytes per step from eight 256-entry tables ("slicing by 8"): the checksum of a
 * frame is most of the cost of encoding or parsing it, and a byte-at-a-time loop is bound by the latency of
 * its dependency chain.
 */
public final class Crc {
    public static final int INITIAL = 0xFFFF;

    /** TABLE[k * 256 + x]: the checksum state after byte x followed by k zero bytes, from state 0. */
    private static final int[] TABLE = new int[8 * 256];

    static {
        for (int x = 0; x < 256; x++) {
            TABLE[x] = accumulate(x, 0);
        }
        for (int k = 1; k < 8; k++) {
            for (int x = 0; x < 256; x++) {
                int prev = TABLE[(k - 1) * 256 + x];
                TABLE[k * 256 + x] = (prev >>> 8) ^ TABLE[prev & 0xFF];
            }
        }
    }

    private Crc() {
    }

    /** Accumulates one byte into a running checksum and returns the new checksum. */
    public static int accumulate(int b, int crc) {
        int tmp = (b ^ crc) & 0xFF;
        tmp = (tmp ^ (tmp << 4)) & 0xFF;
        return ((crc >>> 8) ^ (tmp << 8) ^ (tmp << 3) ^ (tmp >>> 4)) & 0xFFFF;
    }

    /** Accumulates {@code len} bytes of {@code data} starting at {@code off}. */
    public static int accumulate(byte[] data, int off, int len, int crc) {
        final int[] t = TABLE;
        int i = off;
        final int end = off + len;
        // byte loads, not one 8-byte load: the encoder checksums bytes it has just stored field by field, and a
        // wide load over several recent narrow stores stalls the store-to-load forwarding
        for (; i + 8 <= end; i += 8) {
            // only the first two bytes meet the running checksum; the other six lookups do not wait for it
            int v = (crc ^ (data[i] & 0xFF) ^ (data[i + 1] & 0xFF) << 8) & 0xFFFF;
            crc = t[0x700 + (v & 0xFF)] ^ t[0x600 + (v >>> 8)]
                    ^ t[0x500 + (data[i + 2] & 0xFF)] ^ t[0x400 + (data[i + 3] & 0xFF)]
                    ^ t[0x300 + (data[i + 4] & 0xFF)] ^ t[0x200 + (data[i + 5] & 0xFF)]
                    ^ t[0x100 + (data[i + 6] & 0xFF)] ^ t[data[i + 7] & 0xFF];
        }
        if (i + 4 <= end) {
            int v = (crc ^ (data[i] & 0xFF) ^ (data[i + 1] & 0xFF) << 8) & 0xFFFF;
            crc = t[0x300 + (v & 0xFF)] ^ t[0x200 + (v >>> 8)]
                    ^ t[0x100 + (data[i + 2] & 0xFF)] ^ t[data[i + 3] & 0xFF];
            i += 4;
        }
        if (i + 2 <= end) {
            int v = (crc ^ (data[i] & 0xFF) ^ (data[i + 1] & 0xFF) << 8) & 0xFFFF;
            crc = t[0x100 + (v & 0xFF)] ^ t[v >>> 8];
            i += 2;
        }
        if (i < end) {
            crc = (crc >>> 8) ^ t[(crc ^ data[i]) & 0xFF];
        }
        return crc;
    }

    /** Accumulates the ASCII characters of a string (used to compute CRC_EXTRA). */
    public static int accumulate(String s, int crc) {
        for (int i = 0; i < s.length(); i++) {
            crc = accumulate(s.charAt(i), crc);
        }
        return crc;
    }
}
