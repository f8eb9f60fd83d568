package org.ardusim.radio;

/**
 * Frame airtime of IEEE 802.11a OFDM at 6 Mbit/s (the broadcast rate), 24 data bits per 4 µs
 * symbol: {@code 20 µs (preamble + SIGNAL) + 4 µs · ⌈(16 SERVICE + 8·L + 6 tail) / 24⌉}, where the
 * MAC frame length L is the payload plus 64 bytes of headers (UDP 8, IPv4 20, LLC/SNAP 8, MAC 24,
 * FCS 4). Rounded up to whole symbols, never down: 705 B of payload take 1052 µs.
 */
public final class Airtime {

    /** UDP 8 + IPv4 20 + LLC/SNAP 8 + MAC header 24 + FCS 4. */
    public static final int OVERHEAD_BYTES = 64;
    public static final long PREAMBLE_NANOS = 20_000;
    public static final long SYMBOL_NANOS = 4_000;
    public static final int DATA_BITS_PER_SYMBOL = 24;
    /** Airtime of the largest frame ({@link Radio#MAX_PAYLOAD_BYTES}). */
    public static final long MAX_NANOS = nanos(Radio.MAX_PAYLOAD_BYTES);

    private Airtime() {}

    /** Airtime of a frame carrying {@code payloadBytes} of UDP payload, in nanoseconds. */
    public static long nanos(int payloadBytes) {
        if (payloadBytes < 0) {
            throw new IllegalArgumentException("negative payload length " + payloadBytes);
        }
        long bits = 16L + 8L * (payloadBytes + OVERHEAD_BYTES) + 6L;
        long symbols = (bits + DATA_BITS_PER_SYMBOL - 1) / DATA_BITS_PER_SYMBOL;
        return PREAMBLE_NANOS + SYMBOL_NANOS * symbols;
    }
}
