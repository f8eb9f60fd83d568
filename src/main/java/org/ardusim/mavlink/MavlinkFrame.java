package org.ardusim.mavlink;

/**
 * A received frame, as the parser hands it to its handler. The parser reuses one instance: read it (or
 * {@link #decode()} it) inside the callback, never keep it.
 */
public final class MavlinkFrame {
    /** Longest possible frame: MAVLink 2 header 10 + payload 255 + CRC 2 + signature 13. */
    public static final int MAX_FRAME_LENGTH = 280;

    final byte[] payload = new byte[256];
    private final PayloadReader reader = new PayloadReader();
    int version;
    int payloadLength;
    int seq;
    int sysId;
    int compId;
    int msgId;
    int incompatFlags;
    int compatFlags;
    MessageDef def;

    /** 1 or 2. */
    public int version() {
        return version;
    }

    public int seq() {
        return seq;
    }

    public int sysId() {
        return sysId;
    }

    public int compId() {
        return compId;
    }

    public int msgId() {
        return msgId;
    }

    /** Payload bytes received (before zero extension). */
    public int payloadLength() {
        return payloadLength;
    }

    public boolean signed() {
        return (incompatFlags & MavlinkParser.IFLAG_SIGNED) != 0;
    }

    public int compatFlags() {
        return compatFlags;
    }

    public MessageDef def() {
        return def;
    }

    /** A reader over the zero-extended payload, positioned at its first byte. */
    public PayloadReader reader() {
        return reader.reset(payload, 0);
    }

    /** Decodes the payload into a message object of the frame's type. */
    public MavlinkMessage decode() {
        return def.decoder().decode(reader());
    }

    @Override
    public String toString() {
        return "v" + version + " " + def + " seq=" + seq + " sys=" + sysId + " comp=" + compId + " len=" + payloadLength;
    }
}
