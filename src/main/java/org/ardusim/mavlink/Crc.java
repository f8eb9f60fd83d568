package org.ardusim.mavlink;

/** CRC-16/MCRF4XX (the X.25 variant MAVLink uses): polynomial 0x1021 reflected, initial 0xFFFF. */
public final class Crc {
    public static final int INITIAL = 0xFFFF;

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
        for (int i = off, end = off + len; i < end; i++) {
            crc = accumulate(data[i], crc);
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
