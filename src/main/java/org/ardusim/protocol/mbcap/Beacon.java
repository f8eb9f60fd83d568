package org.ardusim.protocol.mbcap;

import java.nio.ByteBuffer;
import java.util.Optional;

/**
 * An MBCAP beacon: who sends, its state and the UAV it is avoiding (−1 none), when the first predicted position
 * holds (experiment clock), and the predicted positions {@code hopS} apart (local metres east, north, altitude).
 * A hop of 0 marks a hovering UAV ({@link #isStatic}). Big-endian: 'M', 'B', id, seq, state, avoiding, time, hop (ms), count, then count × 3 floats.
 */
record Beacon(int uavId, int seq, MbcapState state, int avoiding, long timeNanos, int hopMs, float[] points) {
    private static final int HEADER = 2 + 4 + 4 + 1 + 4 + 8 + 4 + 2;

    /**
     * A hovering UAV's beacon (hop 0): point 0 is where it hovers, at any time; the others are the rest of its
     * mission (waypoints within 400 m), its future path, untimed.
     */
    boolean isStatic() {
        return hopMs == 0 || count() == 1;
    }

    int count() {
        return points.length / 3;
    }

    double east(int i) {
        return points[3 * i];
    }

    double north(int i) {
        return points[3 * i + 1];
    }

    double alt(int i) {
        return points[3 * i + 2];
    }

    byte[] encode() {
        ByteBuffer b = ByteBuffer.allocate(HEADER + 4 * points.length);
        b.put((byte) 'M').put((byte) 'B').putInt(uavId).putInt(seq).put((byte) state.ordinal()).putInt(avoiding)
                .putLong(timeNanos).putInt(hopMs).putShort((short) count());
        for (float f : points) {
            b.putFloat(f);
        }
        return b.array();
    }

    static Optional<Beacon> decode(byte[] f) {
        if (f.length < HEADER || f[0] != 'M' || f[1] != 'B') {
            return Optional.empty();
        }
        ByteBuffer b = ByteBuffer.wrap(f, 2, f.length - 2);
        int id = b.getInt();
        int seq = b.getInt();
        int st = b.get();
        int avoiding = b.getInt();
        long t = b.getLong();
        int hop = b.getInt();
        int n = b.getShort();
        if (st < 0 || st >= MbcapState.values().length || n < 0 || f.length != HEADER + 12 * n) {
            return Optional.empty();
        }
        float[] p = new float[3 * n];
        for (int i = 0; i < p.length; i++) {
            p[i] = b.getFloat();
        }
        return Optional.of(new Beacon(id, seq, MbcapState.values()[st], avoiding, t, hop, p));
    }
}
