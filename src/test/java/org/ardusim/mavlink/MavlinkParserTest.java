package org.ardusim.mavlink;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.ByteBuffer;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.ardusim.mavlink.messages.CommandLong;
import org.ardusim.mavlink.messages.GlobalPositionInt;
import org.ardusim.mavlink.messages.Heartbeat;
import org.junit.jupiter.api.Test;

/** The parser's framing rules: what it accepts, what it rejects, and what it counts. */
class MavlinkParserTest {
    private static final Heartbeat HEARTBEAT = new Heartbeat(MavType.QUADROTOR, MavAutopilot.ARDUPILOTMEGA, 0x51, 4,
            MavState.ACTIVE, 3);
    private static final CommandLong COMMAND = new CommandLong(1, 1, MavCmd.NAV_TAKEOFF, 0, 0f, 0f, 0f, 0f, 0f, 0f,
            10f);

    private final List<Received> received = new ArrayList<>();
    private final MavlinkParser parser = new MavlinkParser(f -> received.add(Received.of(f)));

    private static byte[] frame(MavlinkMessage m, int seq) {
        return MavlinkEncoder.toBytes(m, seq, 1, 1);
    }

    private List<MavlinkMessage> messages() {
        return received.stream().map(Received::message).toList();
    }

    @Test
    void aGoodFrameIsDeliveredAndCounted() {
        parser.feed(frame(HEARTBEAT, 7));
        assertThat(received).singleElement().satisfies(r -> {
            assertThat(r.message()).isEqualTo(HEARTBEAT);
            assertThat(r.seq()).isEqualTo(7);
            assertThat(r.version()).isEqualTo(2);
            assertThat(r.signed()).isFalse();
        });
        assertThat(parser.goodFrames()).isEqualTo(1);
        assertThat(parser.badFrames()).isZero();
        assertThat(parser.discardedBytes()).isZero();
    }

    @Test
    void aFrameWithABadCrcIsRejectedAndCounted() {
        byte[] bad = frame(COMMAND, 1);
        bad[bad.length - 1] ^= 0x40;
        parser.feed(Frames.concat(bad, frame(HEARTBEAT, 2)));
        assertThat(messages()).containsExactly(HEARTBEAT);
        assertThat(parser.crcErrors()).isEqualTo(1);
        assertThat(parser.badFrames()).isGreaterThanOrEqualTo(1);
        assertThat(parser.goodFrames()).isEqualTo(1);
    }

    @Test
    void aFrameWithACorruptedPayloadIsRejected() {
        byte[] bad = frame(COMMAND, 1);
        bad[12] ^= 0x01;
        parser.feed(bad);
        assertThat(received).isEmpty();
        assertThat(parser.crcErrors()).isEqualTo(1);
    }

    @Test
    void aFrameWithAnUnknownIncompatibilityFlagIsDroppedAndCounted() {
        byte[] payload = new byte[Heartbeat.DEF.maxLength()];
        HEARTBEAT.encode(new PayloadWriter().reset(payload, 0));
        byte[] flagged = Frames.v2(Heartbeat.ID, Heartbeat.DEF.crcExtra(), 0x02, 1, payload);
        parser.feed(Frames.concat(flagged, frame(COMMAND, 2)));
        assertThat(messages()).containsExactly(COMMAND);
        assertThat(parser.incompatDropped()).isEqualTo(1);
        assertThat(parser.crcErrors()).isZero();
        assertThat(parser.badFrames()).isEqualTo(1);
    }

    @Test
    void aSignedFrameIsAcceptedAndItsSignatureSkipped() {
        byte[] payload = new byte[Heartbeat.DEF.maxLength()];
        HEARTBEAT.encode(new PayloadWriter().reset(payload, 0));
        byte[] signed = Frames.v2(Heartbeat.ID, Heartbeat.DEF.crcExtra(), MavlinkParser.IFLAG_SIGNED, 1, payload);
        parser.feed(Frames.concat(signed, frame(COMMAND, 2)));
        assertThat(messages()).containsExactly(HEARTBEAT, COMMAND);
        assertThat(received.get(0).signed()).isTrue();
        assertThat(parser.discardedBytes()).isZero();
    }

    @Test
    void aDronefleetSignedFrameIsAccepted() {
        byte[] key = new byte[32];
        Arrays.fill(key, (byte) 7);
        byte[] signed = Dronefleet.frameV2Signed(Dronefleet.toTheirs(COMMAND), 200, 1, 1, 3, 123_456_789L, key);
        parser.feed(Frames.concat(signed, frame(HEARTBEAT, 201)));
        assertThat(messages()).containsExactly(COMMAND, HEARTBEAT);
        assertThat(received.get(0).signed()).isTrue();
        assertThat(received.get(0).seq()).isEqualTo(200);
    }

    @Test
    void garbageBeforeAFrameIsSkippedAndCounted() {
        byte[] garbage = {1, 2, 3, 0x55, 0x10, 0x7F, (byte) 0x80, 0};
        parser.feed(Frames.concat(garbage, frame(HEARTBEAT, 1), garbage, frame(COMMAND, 2)));
        assertThat(messages()).containsExactly(HEARTBEAT, COMMAND);
        assertThat(parser.discardedBytes()).isEqualTo(2L * garbage.length);
    }

    @Test
    void aStartMarkerInsideGarbageDoesNotHideTheFrameAfterIt() {
        // 0xFD announcing a 255-byte payload: the candidate fails once enough bytes are in, and the scan resumes
        byte[] fake = {(byte) 0xFD, (byte) 0xFF, 0, 0, 0, 1, 1, 0, 0, 0};
        byte[] tail = new byte[300];
        parser.feed(Frames.concat(fake, frame(GlobalPositionIntSample.VALUE, 1), tail));
        assertThat(messages()).containsExactly(GlobalPositionIntSample.VALUE);
    }

    @Test
    void aFrameSplitAcrossFeedsIsDeliveredOnceItsLastByteArrives() {
        byte[] f = frame(COMMAND, 3);
        for (int i = 0; i < f.length - 1; i++) {
            parser.feed(f, i, 1);
            assertThat(received).isEmpty();
        }
        parser.feed(f, f.length - 1, 1);
        assertThat(messages()).containsExactly(COMMAND);
    }

    @Test
    void aByteBufferIsConsumedWhole() {
        ByteBuffer b = ByteBuffer.allocateDirect(100);
        b.put(frame(HEARTBEAT, 1)).put(frame(COMMAND, 2)).flip();
        parser.feed(b);
        assertThat(b.hasRemaining()).isFalse();
        assertThat(messages()).containsExactly(HEARTBEAT, COMMAND);
    }

    @Test
    void anUnknownMessageIdIsSkippedAndCounted() {
        byte[] unknown = Frames.v2(0x00ABCD, 0, 0, 1, new byte[] {1, 2, 3});
        parser.feed(Frames.concat(unknown, frame(HEARTBEAT, 2)));
        assertThat(messages()).containsExactly(HEARTBEAT);
        assertThat(parser.unknownIds()).isEqualTo(1);
    }

    @Test
    void aMavlink1FrameWithTheWrongLengthIsRejected() {
        byte[] buf = new byte[MavlinkFrame.MAX_FRAME_LENGTH];
        int n = new MavlinkEncoder(1, 1).encodeV1(HEARTBEAT, 0, 1, 1, buf, 0);
        byte[] v1 = Arrays.copyOf(buf, n);
        v1[1] = (byte) (Heartbeat.DEF.baseLength() - 1);
        parser.feed(Frames.concat(v1, frame(COMMAND, 1)));
        assertThat(messages()).containsExactly(COMMAND);
        assertThat(parser.lengthErrors()).isEqualTo(1);
    }

    @Test
    void mavlink1AndMavlink2FramesMixOnOneStream() {
        byte[] buf = new byte[MavlinkFrame.MAX_FRAME_LENGTH];
        MavlinkEncoder enc = new MavlinkEncoder(5, 6);
        int n1 = enc.encode(HEARTBEAT, true, buf, 0);
        byte[] v1 = Arrays.copyOf(buf, n1);
        int n2 = enc.encode(COMMAND, false, buf, 0);
        byte[] v2 = Arrays.copyOf(buf, n2);
        parser.feed(Frames.concat(v1, v2, v1));
        assertThat(received).extracting(Received::version).containsExactly(1, 2, 1);
        assertThat(received).extracting(Received::seq).containsExactly(0, 1, 0);
        assertThat(received).extracting(Received::sysId).containsOnly(5);
        assertThat(received).extracting(Received::compId).containsOnly(6);
    }

    @Test
    void aFailingHandlerNeitherStopsTheParserNorLosesTheNextFrame() {
        List<Integer> seen = new ArrayList<>();
        MavlinkParser p = new MavlinkParser(f -> {
            seen.add(f.seq());
            if (f.seq() == 1) {
                throw new IllegalStateException("handler bug (expected by this test)");
            }
        });
        p.feed(Frames.concat(frame(HEARTBEAT, 1), frame(HEARTBEAT, 2)));
        assertThat(seen).containsExactly(1, 2);
        assertThat(p.handlerErrors()).isEqualTo(1);
        assertThat(p.goodFrames()).isEqualTo(2);
    }

    @Test
    void aStreamLongerThanTheInternalBufferIsParsedWhole() {
        byte[] one = frame(GlobalPositionIntSample.VALUE, 0);
        int count = 3 * 8192 / one.length + 7;
        byte[][] all = new byte[count][];
        Arrays.fill(all, one);
        byte[] stream = Frames.concat(all);
        for (int off = 0; off < stream.length; off += 5000) {
            parser.feed(stream, off, Math.min(5000, stream.length - off));
        }
        assertThat(received).hasSize(count);
    }

    /** A GLOBAL_POSITION_INT with nothing zero in it. */
    static final class GlobalPositionIntSample {
        static final GlobalPositionInt VALUE = new GlobalPositionInt(987_654L, 394_820_000, -3_460_000, 35_000,
                20_000, -150, 230, -12, 27_000);
    }
}
