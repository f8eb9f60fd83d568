package org.ardusim.protocol.followme;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Arrays;
import org.junit.jupiter.api.Test;

/** The follow-me frames: each decodes to itself, and never as the other kind or from another version. */
class FollowMeMessagesTest {
    private static final MasterMessage POSITION = new MasterMessage(MasterMessage.Type.POSITION, 0, 41, true,
            39.482, -0.346, 10.5, 271.0, 1.25, -4.5);
    private static final SetupMessage IN_SLOT = new SetupMessage(SetupMessage.Status.IN_SLOT, 3, 4, 1, 17,
            0x12345678);

    @Test
    void aMasterMessageDecodesToItself() {
        assertThat(POSITION.encode()).hasSize(MasterMessage.BYTES).hasSize(58);
        assertThat(MasterMessage.decode(POSITION.encode())).contains(POSITION);
        MasterMessage land = new MasterMessage(MasterMessage.Type.LAND, 0, 70_000, false, 1, 2, 3, 4, 5, 6);
        assertThat(MasterMessage.decode(land.encode())).contains(land);
    }

    @Test
    void aSetupMessageDecodesToItselfWithIndicesAbove32767() {
        assertThat(IN_SLOT.encode()).hasSize(SetupMessage.BYTES).hasSize(18);
        assertThat(SetupMessage.decode(IN_SLOT.encode())).contains(IN_SLOT);
        SetupMessage big = new SetupMessage(SetupMessage.Status.FAILED, 40_000, 65_535, 9, -1, -7);
        assertThat(SetupMessage.decode(big.encode())).contains(big);
    }

    @Test
    void setupAndMasterMessagesAreNeverTakenForEachOther() {
        assertThat(MasterMessage.decode(IN_SLOT.encode())).isEmpty();
        assertThat(SetupMessage.decode(POSITION.encode())).isEmpty();
        // a setup frame padded to the master message's length still carries the setup type byte
        assertThat(MasterMessage.decode(Arrays.copyOf(IN_SLOT.encode(), MasterMessage.BYTES))).isEmpty();
        // and a master frame cut to the setup length carries a master type byte
        assertThat(SetupMessage.decode(Arrays.copyOf(POSITION.encode(), SetupMessage.BYTES))).isEmpty();
    }

    @Test
    void anotherVersionOrMagicOrAnUnknownStatusIsIgnored() {
        byte[] f = POSITION.encode();
        f[1] = (byte) (Wire.VERSION + 1);
        assertThat(MasterMessage.decode(f)).isEmpty();
        byte[] g = IN_SLOT.encode();
        g[0] = 'M';
        assertThat(SetupMessage.decode(g)).isEmpty();
        byte[] h = IN_SLOT.encode();
        h[Wire.HEADER_BYTES] = 9;
        assertThat(SetupMessage.decode(h)).isEmpty();
        // the first format: 'F', type 0 (POSITION), 56 bytes, no version
        byte[] old = new byte[56];
        old[0] = 'F';
        assertThat(MasterMessage.decode(old)).isEmpty();
        assertThat(SetupMessage.decode(old)).isEmpty();
    }
}
