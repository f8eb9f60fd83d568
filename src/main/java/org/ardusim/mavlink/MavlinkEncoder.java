package org.ardusim.mavlink;

/**
 * Encodes messages into frames, in a caller's buffer, without allocating. MAVLink 2 payloads lose their
 * trailing zero bytes (never the first), as the spec requires; MAVLink 1 carries the base fields only.
 * One encoder per sending thread (it numbers the frames it writes).
 */
public final class MavlinkEncoder {
    private final PayloadWriter writer = new PayloadWriter();
    private final int sysId;
    private final int compId;
    private int seq;

    public MavlinkEncoder(int sysId, int compId) {
        this.sysId = sysId;
        this.compId = compId;
    }

    /** Encodes with the next sequence number; {@code out} needs {@link MavlinkFrame#MAX_FRAME_LENGTH} bytes from {@code off}. */
    public int encode(MavlinkMessage m, boolean v1, byte[] out, int off) {
        int s = seq;
        seq = (seq + 1) & 0xFF;
        return v1 ? encodeV1(m, s, sysId, compId, out, off) : encodeV2(m, s, sysId, compId, out, off);
    }

    public int encodeV2(MavlinkMessage m, int seqNo, int sys, int comp, byte[] out, int off) {
        MessageDef def = m.def();
        m.encode(writer.reset(out, off + 10));
        int len = def.maxLength();
        while (len > 1 && out[off + 9 + len] == 0) {
            len--;
        }
        int id = def.id();
        out[off] = (byte) MavlinkParser.STX_V2;
        out[off + 1] = (byte) len;
        out[off + 2] = 0;
        out[off + 3] = 0;
        out[off + 4] = (byte) seqNo;
        out[off + 5] = (byte) sys;
        out[off + 6] = (byte) comp;
        out[off + 7] = (byte) id;
        out[off + 8] = (byte) (id >>> 8);
        out[off + 9] = (byte) (id >>> 16);
        int crc = Crc.accumulate(out, off + 1, 9 + len, Crc.INITIAL);
        crc = Crc.accumulate(def.crcExtra(), crc);
        out[off + 10 + len] = (byte) crc;
        out[off + 11 + len] = (byte) (crc >>> 8);
        return 12 + len;
    }

    public int encodeV1(MavlinkMessage m, int seqNo, int sys, int comp, byte[] out, int off) {
        MessageDef def = m.def();
        if (def.id() > 255) {
            throw new IllegalArgumentException(def + " cannot be sent as MAVLink 1");
        }
        // the writer also writes the extensions after the base fields; the CRC below overwrites them
        m.encode(writer.reset(out, off + 6));
        int len = def.baseLength();
        out[off] = (byte) MavlinkParser.STX_V1;
        out[off + 1] = (byte) len;
        out[off + 2] = (byte) seqNo;
        out[off + 3] = (byte) sys;
        out[off + 4] = (byte) comp;
        out[off + 5] = (byte) def.id();
        int crc = Crc.accumulate(out, off + 1, 5 + len, Crc.INITIAL);
        crc = Crc.accumulate(def.crcExtra(), crc);
        out[off + 6 + len] = (byte) crc;
        out[off + 7 + len] = (byte) (crc >>> 8);
        return 8 + len;
    }

    /** Convenience for tests and tools: one MAVLink 2 frame as a new array. */
    public static byte[] toBytes(MavlinkMessage m, int seqNo, int sys, int comp) {
        byte[] out = new byte[MavlinkFrame.MAX_FRAME_LENGTH];
        int n = new MavlinkEncoder(sys, comp).encodeV2(m, seqNo, sys, comp, out, 0);
        return java.util.Arrays.copyOf(out, n);
    }
}
