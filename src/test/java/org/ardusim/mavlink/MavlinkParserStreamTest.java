package org.ardusim.mavlink;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.nio.ByteBuffer;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * A million random bytes with valid frames (MAVLink 1 and 2, signed and unsigned, ours and dronefleet's), cut
 * frames and corrupted frames interleaved: the parser finds exactly the valid frames, in order, however the
 * bytes are chunked, and never throws.
 */
class MavlinkParserStreamTest {
    private static final int GARBAGE_BYTES = 1_000_000;
    private static final byte[] KEY = new byte[32];

    private static byte[] stream;
    private static List<Received> expected;
    private static int corrupted;

    @BeforeAll
    static void buildTheStream() {
        Random rnd = new Random(20261212L);
        rnd.nextBytes(KEY);
        List<MessageDef> defs = MessageRegistry.standard().all();
        MavlinkEncoder encoder = new MavlinkEncoder(1, 1);
        byte[] buf = new byte[MavlinkFrame.MAX_FRAME_LENGTH];
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        expected = new ArrayList<>();
        int garbage = 0;
        while (garbage < GARBAGE_BYTES) {
            int n = rnd.nextInt(4) == 0 ? 0 : rnd.nextInt(2000);
            byte[] g = new byte[n];
            rnd.nextBytes(g);
            out.writeBytes(g);
            garbage += n;

            MessageDef def = defs.get(rnd.nextInt(defs.size()));
            MavlinkMessage m = Dronefleet.random(def, rnd);
            int seq = rnd.nextInt(256);
            int sys = rnd.nextInt(256);
            int comp = rnd.nextInt(256);
            int kind = rnd.nextInt(def.id() <= 255 ? 6 : 3);
            byte[] frame;
            boolean signed = false;
            int version = 2;
            switch (kind) {
                case 0 -> frame = MavlinkEncoder.toBytes(m, seq, sys, comp);
                case 1 -> frame = Dronefleet.frameV2Untruncated(Dronefleet.toTheirs(m), seq, sys, comp);
                case 2 -> {
                    frame = Dronefleet.frameV2Signed(Dronefleet.toTheirs(m), seq, sys, comp, rnd.nextInt(256),
                            rnd.nextLong() >>> 16, KEY);
                    signed = true;
                }
                case 3, 4 -> {
                    frame = java.util.Arrays.copyOf(buf, encoder.encodeV1(m, seq, sys, comp, buf, 0));
                    version = 1;
                }
                default -> {
                    frame = Dronefleet.frameV1(Dronefleet.toTheirs(m), seq, sys, comp, def.baseLength());
                    version = 1;
                }
            }
            int action = rnd.nextInt(10);
            if (action == 0) {
                // a frame cut short before the end of its checksum: never delivered (a signature is not
                // verified, so a frame cut inside its signature would be indistinguishable from a whole one)
                int checked = frame.length - (signed ? 13 : 0);
                out.write(frame, 0, 1 + rnd.nextInt(checked - 1));
            } else if (action == 1) {
                // one payload byte changed: the checksum catches it
                int payloadStart = version == 2 ? 10 : 6;
                int payloadLen = frame[1] & 0xFF;
                frame[payloadStart + rnd.nextInt(payloadLen)] ^= (byte) (1 + rnd.nextInt(255));
                out.writeBytes(frame);
                corrupted++;
            } else {
                out.writeBytes(frame);
                MavlinkMessage value = version == 1 ? MessagesAgainstDronefleetTest.withZeroExtensions(m) : m;
                expected.add(new Received(version, signed, seq, sys, comp, def.id(), frame[1] & 0xFF, value));
            }
        }
        // a tail of garbage: dronefleet's reader drops a frame that ends exactly at the end of its input stream
        byte[] tail = new byte[64];
        rnd.nextBytes(tail);
        out.writeBytes(tail);
        stream = out.toByteArray();
    }

    @Test
    void theStreamIsWhatTheTestPromises() {
        assertThat(stream.length).isGreaterThan(GARBAGE_BYTES);
        assertThat(expected).hasSizeGreaterThan(500);
        assertThat(expected).anyMatch(Received::signed).anyMatch(r -> r.version() == 1)
                .anyMatch(r -> r.version() == 2 && !r.signed());
        assertThat(corrupted).isPositive();
    }

    @Test
    void aMillionRandomBytesWithFramesInterleavedYieldExactlyTheFramesInOrder() {
        List<Received> got = new ArrayList<>();
        MavlinkParser parser = new MavlinkParser(f -> got.add(Received.of(f)));
        parser.feed(stream);
        assertThat(got).isEqualTo(expected); // records: value equality, arrays by content
        assertThat(parser.goodFrames()).isEqualTo(expected.size());
        assertThat(parser.crcErrors()).isGreaterThanOrEqualTo(corrupted);
        assertThat(parser.handlerErrors()).isZero();
    }

    @Test
    void bytesFedInRandomChunksGiveTheSameFrames() {
        Random rnd = new Random(7);
        List<Received> got = new ArrayList<>();
        MavlinkParser parser = new MavlinkParser(f -> got.add(Received.of(f)));
        for (int off = 0; off < stream.length; ) {
            int n = Math.min(stream.length - off, rnd.nextInt(3) == 0 ? 1 + rnd.nextInt(8) : 1 + rnd.nextInt(700));
            parser.feed(stream, off, n);
            off += n;
        }
        assertThat(got).isEqualTo(expected); // records: value equality, arrays by content
    }

    @Test
    void byteBuffersFedInRandomChunksGiveTheSameFrames() {
        Random rnd = new Random(8);
        List<Received> got = new ArrayList<>();
        MavlinkParser parser = new MavlinkParser(f -> got.add(Received.of(f)));
        ByteBuffer whole = ByteBuffer.wrap(stream);
        while (whole.hasRemaining()) {
            int n = Math.min(whole.remaining(), 1 + rnd.nextInt(20_000));
            ByteBuffer chunk = whole.slice().limit(n);
            parser.feed(chunk);
            assertThat(chunk.hasRemaining()).isFalse();
            whole.position(whole.position() + n);
        }
        assertThat(got).isEqualTo(expected); // records: value equality, arrays by content
    }

    @Test
    void dronefleetReadsTheSameFramesFromTheStream() {
        // the oracle agrees with the stream's content (it skips the garbage and the broken frames too)
        List<io.dronefleet.mavlink.MavlinkMessage<?>> theirs = Dronefleet.read(stream);
        List<Integer> theirSeqs = theirs.stream().map(io.dronefleet.mavlink.MavlinkMessage::getSequence).toList();
        assertThat(theirSeqs).containsSubsequence(expected.stream().map(Received::seq).toList());
    }

    @Test
    void pureRandomBytesNeverThrowAndYieldNoFrame() {
        byte[] noise = new byte[GARBAGE_BYTES];
        new Random(99).nextBytes(noise);
        // bias towards start markers and known ids to exercise every rejection path
        Random rnd = new Random(100);
        for (int i = 0; i < noise.length; i += 1 + rnd.nextInt(40)) {
            noise[i] = (byte) (rnd.nextBoolean() ? 0xFD : 0xFE);
        }
        List<Received> got = new ArrayList<>();
        MavlinkParser parser = new MavlinkParser(f -> got.add(Received.of(f)));
        parser.feed(noise);
        assertThat(got).isEmpty();
        assertThat(parser.badFrames()).isPositive();
        assertThat(parser.discardedBytes()).isGreaterThan(noise.length / 2);
    }
}
