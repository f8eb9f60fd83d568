package org.ardusim.mavlink;

import java.util.ArrayList;
import java.util.List;

/**
 * A frame the parser delivered, copied out of the reused {@link MavlinkFrame} (for tests).
 *
 * @param version  1 or 2
 * @param signed   whether the frame carried a signature
 * @param message  the decoded message
 */
record Received(int version, boolean signed, int seq, int sysId, int compId, int msgId, int payloadLength,
                MavlinkMessage message) {

    static Received of(MavlinkFrame f) {
        return new Received(f.version(), f.signed(), f.seq(), f.sysId(), f.compId(), f.msgId(), f.payloadLength(),
                f.decode());
    }

    /** Parses a whole byte array in one feed and returns every frame found. */
    static List<Received> parseAll(byte[] stream) {
        List<Received> out = new ArrayList<>();
        new MavlinkParser(f -> out.add(of(f))).feed(stream);
        return out;
    }

    /** Parses one frame and returns its message; fails unless exactly one frame is found. */
    static Received parseOne(byte[] frame) {
        List<Received> all = parseAll(frame);
        if (all.size() != 1) {
            throw new AssertionError("parsed " + all.size() + " frames from one frame");
        }
        return all.get(0);
    }
}
