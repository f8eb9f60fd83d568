package org.ardusim.mavlink;

import static org.assertj.core.api.Assertions.assertThat;

import org.ardusim.mavlink.messages.CommandAck;
import org.ardusim.mavlink.messages.CommandLong;
import org.ardusim.mavlink.messages.GlobalPositionInt;
import org.ardusim.mavlink.messages.MissionItemReached;
import org.ardusim.mavlink.messages.Statustext;
import org.junit.jupiter.api.Test;

/** MAVLink 2 payload truncation and extension fields, on both the encoding and the parsing side. */
class TruncationTest {

    private static int payloadLength(byte[] v2Frame) {
        return v2Frame[1] & 0xFF;
    }

    @Test
    void trailingZeroFieldsAreNotSentAndReadBackAsZero() {
        // wire order ends with vx, vy, vz, hdg (int16/uint16): vz and hdg zero → 4 bytes fewer
        GlobalPositionInt m = new GlobalPositionInt(123_456L, 394_820_000, -3_460_000, 35_000, 20_000, -150, -230, 0, 0);
        byte[] frame = MavlinkEncoder.toBytes(m, 1, 1, 1);
        assertThat(payloadLength(frame)).isEqualTo(GlobalPositionInt.DEF.maxLength() - 4);
        assertThat(frame).hasSize(12 + 24);
        assertThat(Received.parseOne(frame).message()).isEqualTo(m);
    }

    @Test
    void aZeroByteInsideANonZeroFieldStopsTheTruncation() {
        // hdg = 0x0100: its high byte is the last payload byte and non-zero, its low byte is zero
        GlobalPositionInt m = new GlobalPositionInt(1, 2, 3, 4, 5, 6, 7, 8, 0x0100);
        byte[] frame = MavlinkEncoder.toBytes(m, 1, 1, 1);
        assertThat(payloadLength(frame)).isEqualTo(GlobalPositionInt.DEF.maxLength());
        assertThat(Received.parseOne(frame).message()).isEqualTo(m);
    }

    @Test
    void theFirstPayloadByteIsNeverTruncated() {
        for (MavlinkMessage zero : new MavlinkMessage[] {
                new MissionItemReached(0),
                new CommandLong(0, 0, 0, 0, 0f, 0f, 0f, 0f, 0f, 0f, 0f),
                new CommandAck(0, 0, 0, 0, 0, 0)}) {
            byte[] frame = MavlinkEncoder.toBytes(zero, 0, 1, 1);
            assertThat(payloadLength(frame)).as("%s", zero).isEqualTo(1);
            assertThat(frame[10]).isZero();
            assertThat(Received.parseOne(frame).message()).isEqualTo(zero);
        }
    }

    @Test
    void extensionFieldsRoundTrip() {
        CommandAck ack = new CommandAck(MavCmd.NAV_TAKEOFF, MavResult.IN_PROGRESS, 42, -7, 255, 190);
        byte[] frame = MavlinkEncoder.toBytes(ack, 9, 1, 1);
        assertThat(payloadLength(frame)).isEqualTo(CommandAck.DEF.maxLength());
        assertThat(Received.parseOne(frame).message()).isEqualTo(ack);

        Statustext text = new Statustext(MavSeverity.WARNING, "PreArm: Need Position Estimate", 7, 3);
        assertThat(Received.parseOne(MavlinkEncoder.toBytes(text, 0, 1, 1)).message()).isEqualTo(text);
    }

    @Test
    void zeroExtensionsAreTruncatedAwayAndDecodeAsZero() {
        CommandAck ack = new CommandAck(MavCmd.COMPONENT_ARM_DISARM, MavResult.FAILED, 0, 0, 0, 0);
        byte[] frame = MavlinkEncoder.toBytes(ack, 0, 1, 1);
        assertThat(payloadLength(frame)).isEqualTo(CommandAck.DEF.baseLength());
        assertThat(Received.parseOne(frame).message()).isEqualTo(ack);
    }

    @Test
    void aMavlink1FrameCarriesOnlyTheBaseFieldsAndDecodesWithZeroExtensions() {
        CommandAck ack = new CommandAck(MavCmd.NAV_TAKEOFF, MavResult.DENIED, 42, -7, 255, 190);
        byte[] buf = new byte[MavlinkFrame.MAX_FRAME_LENGTH];
        int n = new MavlinkEncoder(1, 1).encode(ack, true, buf, 0);
        assertThat(n).isEqualTo(8 + CommandAck.DEF.baseLength());
        assertThat(buf[0] & 0xFF).isEqualTo(MavlinkParser.STX_V1);

        Received got = Received.parseOne(java.util.Arrays.copyOf(buf, n));
        assertThat(got.version()).isEqualTo(1);
        assertThat(got.message()).isEqualTo(new CommandAck(MavCmd.NAV_TAKEOFF, MavResult.DENIED, 0, 0, 0, 0));
    }

    @Test
    void aPayloadLongerThanOurDefinitionIsReadUpToOurFields() {
        // a newer peer may send extension fields we do not know: the frame is good, the extra bytes ignored
        CommandAck ack = new CommandAck(MavCmd.NAV_LAND, MavResult.ACCEPTED, 1, 2, 3, 4);
        byte[] payload = new byte[CommandAck.DEF.maxLength() + 5];
        ack.encode(new PayloadWriter().reset(payload, 0));
        java.util.Arrays.fill(payload, CommandAck.DEF.maxLength(), payload.length, (byte) 0x5A);
        byte[] frame = Frames.v2(CommandAck.ID, CommandAck.DEF.crcExtra(), 0, 0, payload);

        Received got = Received.parseOne(frame);
        assertThat(got.payloadLength()).isEqualTo(payload.length);
        assertThat(got.message()).isEqualTo(ack);
    }
}
