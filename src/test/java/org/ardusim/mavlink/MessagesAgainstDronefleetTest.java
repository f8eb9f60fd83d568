package org.ardusim.mavlink;

import static org.assertj.core.api.Assertions.assertThat;

import io.dronefleet.mavlink.annotations.MavlinkFieldInfo;
import io.dronefleet.mavlink.annotations.MavlinkMessageInfo;
import java.lang.reflect.RecordComponent;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/** Every message we define, checked field by field and byte by byte against the dronefleet library. */
class MessagesAgainstDronefleetTest {
    private static final int SAMPLES = 40;

    /** The messages issue 2 asks for. */
    private static final List<String> REQUIRED = List.of("HEARTBEAT", "SYS_STATUS", "SYSTEM_TIME", "SET_MODE",
            "PARAM_REQUEST_READ", "PARAM_REQUEST_LIST", "PARAM_VALUE", "PARAM_SET", "GPS_RAW_INT", "ATTITUDE",
            "LOCAL_POSITION_NED", "GLOBAL_POSITION_INT", "RC_CHANNELS", "RC_CHANNELS_OVERRIDE", "MISSION_ITEM",
            "MISSION_REQUEST", "MISSION_SET_CURRENT", "MISSION_CURRENT", "MISSION_REQUEST_LIST", "MISSION_COUNT",
            "MISSION_CLEAR_ALL", "MISSION_ITEM_REACHED", "MISSION_ACK", "MISSION_REQUEST_INT", "MISSION_ITEM_INT",
            "REQUEST_DATA_STREAM", "VFR_HUD", "COMMAND_INT", "COMMAND_LONG", "COMMAND_ACK",
            "SET_POSITION_TARGET_LOCAL_NED", "SET_POSITION_TARGET_GLOBAL_INT", "POSITION_TARGET_GLOBAL_INT",
            "TIMESYNC", "AUTOPILOT_VERSION", "BATTERY_STATUS", "HOME_POSITION", "SET_HOME_POSITION",
            "MESSAGE_INTERVAL", "EXTENDED_SYS_STATE", "STATUSTEXT", "EKF_STATUS_REPORT", "WIND", "GPS_GLOBAL_ORIGIN");

    static Stream<MessageDef> messages() {
        return MessageRegistry.standard().all().stream();
    }

    private static Random rnd(MessageDef def) {
        return new Random(0x5EED0000L + def.id());
    }

    @Test
    void theRegistryHoldsExactlyTheMessagesTheIssueAsksFor() {
        assertThat(MessageRegistry.standard().all()).extracting(MessageDef::name)
                .containsExactlyInAnyOrderElementsOf(REQUIRED);
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("messages")
    void idAndCrcExtraEqualDronefleets(MessageDef def) {
        MavlinkMessageInfo info = Dronefleet.info(def);
        assertThat(def.id()).isEqualTo(info.id());
        assertThat(def.crcExtra()).as("CRC_EXTRA").isEqualTo(info.crc());
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("messages")
    void fieldsAreDronefleetsInXmlOrderWithTheSameSizesAndExtensions(MessageDef def) {
        List<MavlinkFieldInfo> theirs = Dronefleet.fieldInfos(def);
        List<String> theirNames = new ArrayList<>();
        for (var m : Dronefleet.getters(Dronefleet.theirClass(def))) {
            theirNames.add(m.getName());
        }
        assertThat(def.fields()).hasSameSizeAs(theirs);
        for (int i = 0; i < theirs.size(); i++) {
            FieldDef f = def.fields().get(i);
            MavlinkFieldInfo t = theirs.get(i);
            assertThat(Dronefleet.componentName(f.name())).isEqualTo(theirNames.get(i));
            assertThat(f.type().size()).as(f.name() + " element size").isEqualTo(t.unitSize());
            assertThat(f.arrayLength()).as(f.name() + " array length").isEqualTo(t.arraySize());
            assertThat(f.extension()).as(f.name() + " extension").isEqualTo(t.extension());
        }
        int base = 0;
        int max = 0;
        for (MavlinkFieldInfo t : theirs) {
            int size = t.unitSize() * Math.max(1, t.arraySize());
            max += size;
            base += t.extension() ? 0 : size;
        }
        assertThat(def.baseLength()).isEqualTo(base);
        assertThat(def.maxLength()).isEqualTo(max);
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("messages")
    void recordComponentsAreTheFieldsInXmlOrder(MessageDef def) {
        RecordComponent[] comps = Dronefleet.ourClass(def).getRecordComponents();
        assertThat(comps).extracting(RecordComponent::getName)
                .containsExactlyElementsOf(def.fields().stream().map(f -> Dronefleet.componentName(f.name())).toList());
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("messages")
    void encodeWritesExactlyMaxLengthBytes(MessageDef def) {
        Random rnd = rnd(def);
        PayloadWriter w = new PayloadWriter();
        byte[] buf = new byte[300];
        for (int i = 0; i < SAMPLES; i++) {
            MavlinkMessage m = Dronefleet.random(def, rnd);
            assertThat(m.def()).isSameAs(def);
            m.encode(w.reset(buf, 7));
            assertThat(w.length()).isEqualTo(def.maxLength());
        }
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("messages")
    void ourFramesDecodeToTheSameValuesWithDronefleet(MessageDef def) {
        Random rnd = rnd(def);
        for (int i = 0; i < SAMPLES; i++) {
            MavlinkMessage ours = Dronefleet.random(def, rnd);
            byte[] frame = MavlinkEncoder.toBytes(ours, i, 1 + i, 200 - i);
            Dronefleet.Read read = Dronefleet.readOne(frame);
            assertThat(read.version()).isEqualTo(2);
            assertThat(read.seq()).isEqualTo(i);
            assertThat(read.sysId()).isEqualTo(1 + i);
            assertThat(read.compId()).isEqualTo(200 - i);
            assertThat(Dronefleet.toOurs(read.payload(), ours.getClass())).isEqualTo(ours);
        }
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("messages")
    void dronefleetFramesDecodeToTheSameValuesWithOurs(MessageDef def) {
        Random rnd = rnd(def);
        for (int i = 0; i < SAMPLES; i++) {
            MavlinkMessage expected = Dronefleet.random(def, rnd);
            Object theirs = Dronefleet.toTheirs(expected);
            byte[] frame = i % 2 == 0 ? Dronefleet.frameV2Untruncated(theirs, i, 3, 4) : Dronefleet.frameV2(theirs, i, 3, 4);
            Received got = Received.parseOne(frame);
            assertThat(got.version()).isEqualTo(2);
            assertThat(got.seq()).isEqualTo(i);
            assertThat(got.sysId()).isEqualTo(3);
            assertThat(got.compId()).isEqualTo(4);
            assertThat(got.msgId()).isEqualTo(def.id());
            assertThat(got.message()).isInstanceOf(expected.getClass());
            assertThat(got.message()).isEqualTo(expected);
        }
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("messages")
    void v2FramesAreByteForByteIdenticalToDronefleets(MessageDef def) {
        Random rnd = rnd(def);
        for (int i = 0; i < SAMPLES; i++) {
            MavlinkMessage m = Dronefleet.random(def, rnd);
            int seq = rnd.nextInt(256);
            int sys = rnd.nextInt(256);
            int comp = rnd.nextInt(256);
            assertThat(MavlinkEncoder.toBytes(m, seq, sys, comp))
                    .as("%s", m)
                    .isEqualTo(Dronefleet.frameV2(Dronefleet.toTheirs(m), seq, sys, comp));
        }
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("messages")
    void v2FramesWithoutTrailingZerosAreExactlyWhatDronefleetSends(MessageDef def) {
        Random rnd = rnd(def);
        int compared = 0;
        for (int i = 0; i < SAMPLES; i++) {
            MavlinkMessage m = Dronefleet.random(def, rnd);
            byte[] ours = MavlinkEncoder.toBytes(m, i, 5, 6);
            if (ours.length - 12 < def.maxLength()) {
                continue; // dronefleet would send the trailing zeros we truncate
            }
            compared++;
            assertThat(ours).isEqualTo(Dronefleet.frameV2Untruncated(Dronefleet.toTheirs(m), i, 5, 6));
        }
        assertThat(compared).isPositive();
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("messages")
    void v1FramesAgreeWithDronefleetOnTheBaseFields(MessageDef def) {
        if (def.id() > 255) {
            return;
        }
        Random rnd = rnd(def);
        MavlinkEncoder enc = new MavlinkEncoder(9, 10);
        byte[] buf = new byte[MavlinkFrame.MAX_FRAME_LENGTH];
        for (int i = 0; i < SAMPLES; i++) {
            MavlinkMessage m = Dronefleet.random(def, rnd);
            MavlinkMessage baseOnly = Received.parseOne(MavlinkEncoder.toBytes(m, 0, 1, 1)).message();
            int n = enc.encodeV1(m, i, 9, 10, buf, 0);
            byte[] ours = java.util.Arrays.copyOf(buf, n);
            assertThat(n).isEqualTo(8 + def.baseLength());
            assertThat(ours).isEqualTo(Dronefleet.frameV1(Dronefleet.toTheirs(m), i, 9, 10, def.baseLength()));
            Received got = Received.parseOne(ours);
            assertThat(got.version()).isEqualTo(1);
            // what a v1 frame can carry: the base fields; extensions read as zero
            MavlinkMessage expected = withZeroExtensions(baseOnly);
            assertThat(got.message()).isEqualTo(expected);
            assertThat(Dronefleet.toOurs(Dronefleet.readOne(ours).payload(), m.getClass())).isEqualTo(expected);
        }
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("messages")
    void twoDecodingsOfOneFrameAreEqualValuesAndOtherValuesAreNot(MessageDef def) {
        Random rnd = rnd(def);
        MavlinkMessage a = Dronefleet.random(def, rnd);
        MavlinkMessage b = Dronefleet.random(def, rnd);
        byte[] frame = MavlinkEncoder.toBytes(a, 0, 1, 1);
        MavlinkMessage first = Received.parseOne(frame).message();
        MavlinkMessage second = Received.parseOne(frame).message();
        assertThat(first).isNotSameAs(second).isEqualTo(second).hasSameHashCodeAs(second).isEqualTo(a);
        assertThat(first.toString()).isEqualTo(a.toString()).doesNotContain("[B@", "[I@", "[F@");
        assertThat(first).isNotEqualTo(b);
    }

    /** The same message with every extension field zero (through our own payload: base bytes kept, rest zeroed). */
    static MavlinkMessage withZeroExtensions(MavlinkMessage m) {
        byte[] payload = new byte[256];
        m.encode(new PayloadWriter().reset(payload, 0));
        java.util.Arrays.fill(payload, m.def().baseLength(), payload.length, (byte) 0);
        return m.def().decoder().decode(new PayloadReader().reset(payload, 0));
    }
}
