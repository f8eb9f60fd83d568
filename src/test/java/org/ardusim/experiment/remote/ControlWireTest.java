package org.ardusim.experiment.remote;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import java.util.List;
import java.util.Optional;
import org.ardusim.experiment.Swarm;
import org.ardusim.experiment.remote.ControlWire.CommandMessage;
import org.ardusim.experiment.remote.ControlWire.Message;
import org.ardusim.experiment.remote.ControlWire.StatusMessage;
import org.junit.jupiter.api.Test;

class ControlWireTest {
    private static final ControlKey KEY = ControlKey.fromPassphrase("test");

    private static UavStatus status(String protocolState, String ackText) {
        return new UavStatus(12, "FLYING", 39.4823456, -0.3456789, 25.5, 271.25, 4.75, "GUIDED", true, 87.5,
                Double.NaN, "follow-me", protocolState, 0x1234_5678_9ABCL, 42, ackText);
    }

    private static CommandMessage setup() {
        return new CommandMessage(-77L, 3, ControlWire.TO_ALL, ControlCommand.SETUP, Optional.of(new Swarm(List.of(
                new Swarm.Member(12, 39.4823456, -0.3456789), new Swarm.Member(3, -33.8688197, 151.2092955),
                new Swarm.Member(7, Double.NaN, Double.NaN)))));
    }

    private static Optional<Message> decode(byte[] datagram) {
        return ControlWire.decode(datagram, KEY);
    }

    /** {@code datagram} with its MAC recomputed after {@code edit} changed the bytes before it. */
    private static byte[] resealed(byte[] datagram, java.util.function.Consumer<ByteBuffer> edit) {
        byte[] body = Arrays.copyOf(datagram, datagram.length - ControlKey.MAC_BYTES);
        edit.accept(ByteBuffer.wrap(body));
        return seal(body);
    }

    private static byte[] seal(byte[] body) {
        byte[] out = Arrays.copyOf(body, body.length + ControlKey.MAC_BYTES);
        System.arraycopy(KEY.mac(body, 0, body.length), 0, out, body.length, ControlKey.MAC_BYTES);
        return out;
    }

    @Test
    void aStatusRoundTripsWithItsNaNs() {
        UavStatus s = status("", "setup accepted: member 3 of 3");
        Message m = decode(ControlWire.encodeStatus(s, KEY)).orElseThrow();

        UavStatus back = ((StatusMessage) m).status();
        assertThat(back).usingRecursiveComparison().ignoringFields("latDeg", "lonDeg", "batteryVolts").isEqualTo(s);
        assertThat(back.latDeg()).isCloseTo(39.4823456, within(1e-9));
        assertThat(back.lonDeg()).isCloseTo(-0.3456789, within(1e-9));
        assertThat(back.batteryVolts()).isNaN();
    }

    @Test
    void anUnknownPositionAndAltitudeComeBackAsNaN() {
        UavStatus s = new UavStatus(0, "WAITING_SETUP", Double.NaN, Double.NaN, Double.NaN, Double.NaN, 0, "",
                false, -1, Double.NaN, "none", "", 0, 0, "");
        UavStatus back = ((StatusMessage) decode(ControlWire.encodeStatus(s, KEY)).orElseThrow()).status();

        assertThat(back.latDeg()).isNaN();
        assertThat(back.lonDeg()).isNaN();
        assertThat(back.altRelM()).isNaN();
        assertThat(back.headingDeg()).isNaN();
        assertThat(back.batteryPercent()).isEqualTo(-1);
        assertThat(back.armed()).isFalse();
        assertThat(back.mode()).isEmpty();
    }

    @Test
    void longStringsAreCutTo64BytesAtACharacterBoundary() {
        String ascii = "a".repeat(70);
        String twoByte = "a".repeat(63) + "é";
        String fourByte = "b".repeat(62) + "\uD83D\uDE00";
        UavStatus s = new UavStatus(1, ascii, 0, 0, 0, 0, 0, twoByte, false, 0, 0, fourByte, "ñ".repeat(40),
                1, 1, null);

        UavStatus back = ((StatusMessage) decode(ControlWire.encodeStatus(s, KEY)).orElseThrow()).status();

        assertThat(back.state()).isEqualTo("a".repeat(64));
        assertThat(back.mode()).isEqualTo("a".repeat(63));
        assertThat(back.protocol()).isEqualTo("b".repeat(62));
        assertThat(back.protocolState()).isEqualTo("ñ".repeat(32));
        assertThat(back.ackText()).isEmpty();
        assertThat("b".repeat(60) + "\uD83D\uDE00")
                .isEqualTo(new String(ControlWire.utf8Truncated("b".repeat(60) + "\uD83D\uDE00"),
                        StandardCharsets.UTF_8));
    }

    @Test
    void aSetupRoundTripsWithItsSwarmSortedAndItsUnknownPositions() {
        CommandMessage back = (CommandMessage) decode(ControlWire.encodeCommand(setup(), KEY)).orElseThrow();

        assertThat(back.session()).isEqualTo(-77L);
        assertThat(back.seq()).isEqualTo(3);
        assertThat(back.target()).isEqualTo(-1);
        assertThat(back.command()).isEqualTo(ControlCommand.SETUP);
        Swarm swarm = back.swarm().orElseThrow();
        assertThat(swarm.members()).extracting(Swarm.Member::id).containsExactly(3, 7, 12);
        assertThat(swarm.members().get(0).latDeg()).isCloseTo(-33.8688197, within(1e-9));
        assertThat(swarm.members().get(0).lonDeg()).isCloseTo(151.2092955, within(1e-9));
        assertThat(swarm.members().get(1).latDeg()).isNaN();
        assertThat(swarm.members().get(2).lonDeg()).isCloseTo(-0.3456789, within(1e-9));
    }

    @Test
    void everyOtherCommandRoundTripsWithoutMembers() {
        for (ControlCommand c : ControlCommand.values()) {
            if (c == ControlCommand.SETUP) {
                continue;
            }
            CommandMessage sent = new CommandMessage(Long.MAX_VALUE, 9_000_000_000L, 7, c, Optional.empty());
            byte[] datagram = ControlWire.encodeCommand(sent, KEY);
            assertThat(datagram).hasSize(4 + 8 + 8 + 4 + 1 + 2 + 16);
            assertThat(decode(datagram)).contains(sent);
        }
    }

    @Test
    void flippingAnyBitOfADatagramGetsItRejected() {
        for (byte[] datagram : List.of(ControlWire.encodeCommand(setup(), KEY),
                ControlWire.encodeStatus(status("x", "y"), KEY))) {
            assertThat(decode(datagram)).isPresent();
            for (int i = 0; i < datagram.length; i++) {
                for (int bit = 0; bit < 8; bit++) {
                    byte[] tampered = datagram.clone();
                    tampered[i] ^= (byte) (1 << bit);
                    assertThat(decode(tampered)).as("byte %d bit %d flipped", i, bit).isEmpty();
                }
            }
        }
    }

    @Test
    void anotherKeyOrATruncatedOrExtendedDatagramIsRejected() {
        byte[] datagram = ControlWire.encodeCommand(setup(), KEY);
        assertThat(ControlWire.decode(datagram, ControlKey.defaultKey())).isEmpty();
        for (int n = 0; n < datagram.length; n++) {
            assertThat(decode(Arrays.copyOf(datagram, n))).as("first %d bytes", n).isEmpty();
        }
        assertThat(decode(Arrays.copyOf(datagram, datagram.length + 1))).isEmpty();
        assertThat(decode(new byte[0])).isEmpty();
    }

    @Test
    void wellAuthenticatedButMalformedDatagramsAreRejected() {
        byte[] cmd = ControlWire.encodeCommand(new CommandMessage(5, 1, 3, ControlCommand.LAND, Optional.empty()),
                KEY);
        byte[] setup = ControlWire.encodeCommand(setup(), KEY);
        byte[] status = ControlWire.encodeStatus(status("", ""), KEY);
        // the unedited reseal is accepted: the edits below are what gets them rejected
        assertThat(decode(resealed(cmd, b -> { }))).isPresent();
        assertThat(decode(resealed(status, b -> { }))).isPresent();

        assertThat(decode(resealed(cmd, b -> b.put(0, (byte) 0xA6)))).as("magic").isEmpty();
        assertThat(decode(resealed(cmd, b -> b.put(2, (byte) 2)))).as("version").isEmpty();
        assertThat(decode(resealed(cmd, b -> b.put(3, (byte) 3)))).as("type").isEmpty();
        assertThat(decode(resealed(cmd, b -> b.put(3, ControlWire.TYPE_STATUS)))).as("type status").isEmpty();
        assertThat(decode(resealed(cmd, b -> b.putLong(4, 0)))).as("session 0").isEmpty();
        assertThat(decode(resealed(cmd, b -> b.putLong(12, 0)))).as("seq 0").isEmpty();
        assertThat(decode(resealed(cmd, b -> b.putInt(20, -2)))).as("target -2").isEmpty();
        assertThat(decode(resealed(cmd, b -> b.put(24, (byte) ControlCommand.values().length))))
                .as("command out of range").isEmpty();
        assertThat(decode(resealed(cmd, b -> b.put(24, (byte) 0xFF)))).as("command 255").isEmpty();
        assertThat(decode(resealed(cmd, b -> b.put(24, (byte) 0)))).as("SETUP without members").isEmpty();
        assertThat(decode(resealed(cmd, b -> b.putShort(25, (short) 1)))).as("count beyond the end").isEmpty();
        assertThat(decode(resealed(setup, b -> b.put(24, (byte) ControlCommand.START.ordinal()))))
                .as("START with members").isEmpty();
        assertThat(decode(resealed(setup, b -> b.putShort(25, (short) 2)))).as("count short").isEmpty();
        assertThat(decode(resealed(setup, b -> b.putInt(27 + 12, b.getInt(27))))).as("an id twice").isEmpty();
        assertThat(decode(seal(Arrays.copyOf(Arrays.copyOf(cmd, cmd.length - 16), cmd.length - 15))))
                .as("a byte left over").isEmpty();

        // status: uavId int32 at 4, state string at 8
        assertThat(decode(resealed(status, b -> b.put(8, (byte) 65)))).as("string over 64 bytes").isEmpty();
        assertThat(decode(resealed(status, b -> b.put(8, (byte) 200)))).as("string beyond the end").isEmpty();
        int stateLen = "FLYING".length();
        assertThat(decode(resealed(status, b -> b.put(9, (byte) 0xC3)))).as("invalid UTF-8").isEmpty();
        int modeAt = 8 + 1 + stateLen + 4 + 4 + 4 + 4 + 4;
        int armedAt = modeAt + 1 + "GUIDED".length();
        assertThat(decode(resealed(status, b -> b.put(armedAt, (byte) 0)))).as("armed 0 still fine").isPresent();
        assertThat(decode(resealed(status, b -> b.put(armedAt, (byte) 2)))).as("armed 2").isEmpty();
    }

    @Test
    void randomBytesNeverThrowAndAreRejected() {
        java.util.Random random = new java.util.Random(1);
        for (int i = 0; i < 2_000; i++) {
            byte[] junk = new byte[random.nextInt(120)];
            random.nextBytes(junk);
            if (junk.length > 3 && i % 2 == 0) {
                junk[0] = ControlWire.MAGIC_0;
                junk[1] = ControlWire.MAGIC_1;
                junk[2] = ControlWire.VERSION;
                junk[3] = (byte) (1 + i % 4 / 2);
            }
            assertThat(decode(junk)).isEmpty();
        }
    }

    @Test
    void positionsBeyond180DegreesOrNotFiniteAreSentAsUnknown() {
        assertThat(ControlWire.toDegE7(180)).isEqualTo(1_800_000_000);
        assertThat(ControlWire.toDegE7(-180)).isEqualTo(-1_800_000_000);
        assertThat(ControlWire.toDegE7(180.5)).isEqualTo(ControlWire.NO_POSITION);
        assertThat(ControlWire.toDegE7(Double.POSITIVE_INFINITY)).isEqualTo(ControlWire.NO_POSITION);
        assertThat(ControlWire.fromDegE7(ControlWire.toDegE7(Double.NaN))).isNaN();
    }
}
