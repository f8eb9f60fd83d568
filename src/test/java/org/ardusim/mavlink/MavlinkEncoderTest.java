package org.ardusim.mavlink;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.ardusim.mavlink.messages.AutopilotVersion;
import org.ardusim.mavlink.messages.Heartbeat;
import org.junit.jupiter.api.Test;

class MavlinkEncoderTest {
    private static final Heartbeat HEARTBEAT = new Heartbeat(MavType.QUADROTOR, MavAutopilot.ARDUPILOTMEGA, 0x51, 4,
            MavState.ACTIVE, 3);

    @Test
    void framesAreNumberedFrom0AndTheSequenceWrapsAfter255() {
        MavlinkEncoder enc = new MavlinkEncoder(7, 8);
        byte[] buf = new byte[MavlinkFrame.MAX_FRAME_LENGTH];
        for (int i = 0; i < 258; i++) {
            enc.encode(HEARTBEAT, i % 2 == 0, buf, 0);
            int seq = buf[(buf[0] & 0xFF) == MavlinkParser.STX_V1 ? 2 : 4] & 0xFF;
            assertThat(seq).isEqualTo(i & 0xFF);
        }
    }

    @Test
    void aFrameIsWrittenAtTheGivenOffsetAndNothingOutsideIt() {
        byte[] buf = new byte[MavlinkFrame.MAX_FRAME_LENGTH + 40];
        java.util.Arrays.fill(buf, (byte) 0x33);
        int n = new MavlinkEncoder(1, 1).encode(HEARTBEAT, false, buf, 20);
        byte[] alone = MavlinkEncoder.toBytes(HEARTBEAT, 0, 1, 1);
        assertThat(java.util.Arrays.copyOfRange(buf, 20, 20 + n)).isEqualTo(alone);
        for (int i = 0; i < 20; i++) {
            assertThat(buf[i]).isEqualTo((byte) 0x33);
        }
    }

    @Test
    void aMessageWithAnIdAbove255CannotBeSentAsMavlink1() {
        AutopilotVersion v = new AutopilotVersion(0, 0, 0, 0, 0, new byte[8], new byte[8], new byte[8], 0, 0, 0,
                new byte[18]);
        // AUTOPILOT_VERSION is 148 and fits; use a definition of our own for an id above 255
        MessageDef high = MessageDef.builder(300, "HIGH").u8("a").build(r -> null);
        MavlinkMessage m = new MavlinkMessage() {
            @Override
            public MessageDef def() {
                return high;
            }

            @Override
            public void encode(PayloadWriter w) {
                w.u8(1);
            }
        };
        byte[] buf = new byte[MavlinkFrame.MAX_FRAME_LENGTH];
        assertThat(new MavlinkEncoder(1, 1).encode(v, true, buf, 0)).isEqualTo(8 + AutopilotVersion.DEF.baseLength());
        assertThatThrownBy(() -> new MavlinkEncoder(1, 1).encode(m, true, buf, 0))
                .isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void theLongestMessageFitsTheMaximumFrameLength() {
        int longest = MessageRegistry.standard().all().stream().mapToInt(MessageDef::maxLength).max().orElseThrow();
        assertThat(12 + longest + 13).isLessThanOrEqualTo(MavlinkFrame.MAX_FRAME_LENGTH);
    }
}
