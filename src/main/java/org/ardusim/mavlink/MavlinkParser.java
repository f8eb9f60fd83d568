package org.ardusim.mavlink;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Finds MAVLink 1 and 2 frames in a byte stream. A candidate starts at a start marker; one that fails (unknown
 * id, impossible MAVLink 1 length, bad CRC) costs one byte and the scan resumes right after its marker, so a good
 * frame is never lost to garbage before it. Signed MAVLink 2 frames are accepted (the 13-byte signature is skipped,
 * not verified); frames with incompatibility flags this parser does not know are dropped. Nothing is allocated
 * per frame: when nothing is pending the caller's bytes are scanned where they are, otherwise they are appended
 * to one internal buffer; only the payload is copied, into the one reused {@link MavlinkFrame}.
 *
 * <p>Two consequences of the format a caller may meet: a garbage start marker announcing a long payload holds
 * back the frames after it until enough bytes have arrived to refute it (at most 279 bytes); and a signed frame
 * cut inside its signature takes the next bytes as the rest of it (the signature is not checked).
 *
 * <p>Not thread-safe: one parser per link, fed by that link's reader; the handler must not feed the same parser.
 */
public final class MavlinkParser {
    public static final int STX_V1 = 0xFE;
    public static final int STX_V2 = 0xFD;
    public static final int IFLAG_SIGNED = 0x01;
    private static final int KNOWN_IFLAGS = IFLAG_SIGNED;
    private static final int SIGNATURE_LENGTH = 13;
    private static final Logger LOG = LoggerFactory.getLogger(MavlinkParser.class);

    private final MessageRegistry registry;
    private final FrameHandler handler;
    private final MavlinkFrame frame = new MavlinkFrame();
    private final byte[] buf = new byte[8192];
    private int head;
    private int tail;

    private long goodFrames;
    private long crcErrors;
    private long unknownIds;
    private long lengthErrors;
    private long incompatDropped;
    private long discardedBytes;
    private long handlerErrors;

    public MavlinkParser(MessageRegistry registry, FrameHandler handler) {
        this.registry = registry;
        this.handler = handler;
    }

    public MavlinkParser(FrameHandler handler) {
        this(MessageRegistry.standard(), handler);
    }

    /** Feeds {@code len} bytes; every complete good frame among them is handed to the handler before this returns. */
    public void feed(byte[] data, int off, int len) {
        if (head == tail && len > 0) {
            // nothing pending: scan the caller's bytes where they are and keep only an incomplete tail
            int end = off + len;
            int p = scan(data, off, end);
            head = 0;
            tail = 0;
            off = p;
            len = end - p;
        }
        while (len > 0) {
            if (tail == buf.length) {
                compact();
            }
            int n = Math.min(len, buf.length - tail);
            System.arraycopy(data, off, buf, tail, n);
            tail += n;
            off += n;
            len -= n;
            scanBuffer();
        }
    }

    public void feed(byte[] data) {
        feed(data, 0, data.length);
    }

    /** Feeds the bytes between a buffer's position and limit, and consumes them. */
    public void feed(java.nio.ByteBuffer src) {
        if (src.hasArray()) {
            int n = src.remaining();
            feed(src.array(), src.arrayOffset() + src.position(), n);
            src.position(src.position() + n);
            return;
        }
        while (src.hasRemaining()) {
            if (tail == buf.length) {
                compact();
            }
            int n = Math.min(src.remaining(), buf.length - tail);
            src.get(buf, tail, n);
            tail += n;
            scanBuffer();
        }
    }

    private void compact() {
        int n = tail - head;
        System.arraycopy(buf, head, buf, 0, n);
        head = 0;
        tail = n;
    }

    private void scanBuffer() {
        head = scan(buf, head, tail);
        if (head == tail) {
            head = 0;
            tail = 0;
        } else if (head > buf.length / 2) {
            compact();
        }
    }

    /** Delivers every good frame in {@code b[p..end)} and returns where the unconsumed bytes begin. */
    private int scan(final byte[] b, int p, final int end) {
        while (p < end) {
            int stx = b[p] & 0xFF;
            if (stx != STX_V2 && stx != STX_V1) {
                p++;
                discardedBytes++;
                continue;
            }
            int avail = end - p;
            int frameLen;
            if (stx == STX_V2) {
                if (avail < 10) {
                    break;
                }
                int len = b[p + 1] & 0xFF;
                int iflags = b[p + 2] & 0xFF;
                int msgId = (b[p + 7] & 0xFF) | (b[p + 8] & 0xFF) << 8 | (b[p + 9] & 0xFF) << 16;
                MessageDef def = registry.get(msgId);
                if (def == null) {
                    unknownIds++;
                    p++;
                    discardedBytes++;
                    continue;
                }
                frameLen = 12 + len + ((iflags & IFLAG_SIGNED) != 0 ? SIGNATURE_LENGTH : 0);
                if (avail < frameLen) {
                    break;
                }
                int crc = Crc.accumulate(b, p + 1, 9 + len, Crc.INITIAL);
                crc = Crc.accumulate(def.crcExtra(), crc);
                int got = (b[p + 10 + len] & 0xFF) | (b[p + 11 + len] & 0xFF) << 8;
                if (crc != got) {
                    crcErrors++;
                    p++;
                    discardedBytes++;
                    continue;
                }
                if ((iflags & ~KNOWN_IFLAGS) != 0) {
                    incompatDropped++;
                    p += frameLen;
                    continue;
                }
                fill(def, 2, len, b, p + 10, b[p + 4], b[p + 5], b[p + 6], msgId);
                frame.incompatFlags = iflags;
                frame.compatFlags = b[p + 3] & 0xFF;
            } else {
                if (avail < 6) {
                    break;
                }
                int len = b[p + 1] & 0xFF;
                int msgId = b[p + 5] & 0xFF;
                MessageDef def = registry.get(msgId);
                if (def == null) {
                    unknownIds++;
                    p++;
                    discardedBytes++;
                    continue;
                }
                if (len != def.baseLength()) {
                    lengthErrors++;
                    p++;
                    discardedBytes++;
                    continue;
                }
                frameLen = 8 + len;
                if (avail < frameLen) {
                    break;
                }
                int crc = Crc.accumulate(b, p + 1, 5 + len, Crc.INITIAL);
                crc = Crc.accumulate(def.crcExtra(), crc);
                int got = (b[p + 6 + len] & 0xFF) | (b[p + 7 + len] & 0xFF) << 8;
                if (crc != got) {
                    crcErrors++;
                    p++;
                    discardedBytes++;
                    continue;
                }
                fill(def, 1, len, b, p + 6, b[p + 2], b[p + 3], b[p + 4], msgId);
                frame.incompatFlags = 0;
                frame.compatFlags = 0;
            }
            p += frameLen;
            goodFrames++;
            try {
                handler.onFrame(frame);
            } catch (RuntimeException e) {
                handlerErrors++;
                LOG.warn("frame handler failed on {}", frame, e);
            }
        }
        return p;
    }

    private void fill(MessageDef def, int version, int len, byte[] b, int payloadOff, byte seq, byte sys, byte comp, int msgId) {
        MavlinkFrame f = frame;
        int copy = Math.min(len, def.maxLength());
        System.arraycopy(b, payloadOff, f.payload, 0, copy);
        for (int i = copy; i < def.maxLength(); i++) {
            f.payload[i] = 0;
        }
        f.def = def;
        f.version = version;
        f.payloadLength = len;
        f.seq = seq & 0xFF;
        f.sysId = sys & 0xFF;
        f.compId = comp & 0xFF;
        f.msgId = msgId;
    }

    /** Frames delivered. */
    public long goodFrames() {
        return goodFrames;
    }

    /** Candidates whose checksum did not match. */
    public long crcErrors() {
        return crcErrors;
    }

    /** Candidates with a message id this parser has no definition for. */
    public long unknownIds() {
        return unknownIds;
    }

    /** MAVLink 1 candidates whose length differs from the message's. */
    public long lengthErrors() {
        return lengthErrors;
    }

    /** Good frames dropped for incompatibility flags this parser does not understand. */
    public long incompatDropped() {
        return incompatDropped;
    }

    /** Bytes skipped while looking for a frame. */
    public long discardedBytes() {
        return discardedBytes;
    }

    /** Every rejected candidate, whatever the reason. */
    public long badFrames() {
        return crcErrors + unknownIds + lengthErrors + incompatDropped;
    }

    public long handlerErrors() {
        return handlerErrors;
    }
}
