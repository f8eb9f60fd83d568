package org.ardusim.mavlink;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.ardusim.mavlink.messages.Heartbeat;
import org.junit.jupiter.api.Test;

/** What a message definition derives from its XML-order field list. */
class MessageDefTest {

    private static MessageDef.Builder sample() {
        return MessageDef.builder(1000, "SAMPLE")
                .u8("a").f32("b").u16("c").chars("d", 3).i32("e").f64("f").u8("g");
    }

    @Test
    void wireOrderSortsBaseFieldsByElementSizeKeepingXmlOrderOnTies() {
        MessageDef def = sample().build(r -> null);
        assertThat(def.wireOrder()).extracting(FieldDef::name).containsExactly("f", "b", "e", "c", "a", "d", "g");
        assertThat(def.fields()).extracting(FieldDef::name).containsExactly("a", "b", "c", "d", "e", "f", "g");
    }

    @Test
    void arraysSortByTheirElementSizeNotTheirLength() {
        MessageDef def = MessageDef.builder(1001, "ARRAYS")
                .array("bytes", FieldType.UINT8, 20).u16("half").array("floats", FieldType.FLOAT, 2)
                .build(r -> null);
        assertThat(def.wireOrder()).extracting(FieldDef::name).containsExactly("floats", "half", "bytes");
        assertThat(def.baseLength()).isEqualTo(20 + 2 + 8);
    }

    @Test
    void extensionsComeAfterTheBaseFieldsInXmlOrderAndCountOnlyInTheMaxLength() {
        MessageDef def = sample().extensions().u8("x1").f64("x2").build(r -> null);
        assertThat(def.wireOrder()).extracting(FieldDef::name)
                .containsExactly("f", "b", "e", "c", "a", "d", "g", "x1", "x2");
        assertThat(def.baseLength()).isEqualTo(1 + 4 + 2 + 3 + 4 + 8 + 1);
        assertThat(def.maxLength()).isEqualTo(def.baseLength() + 9);
    }

    @Test
    void crcExtraIgnoresExtensionFields() {
        MessageDef plain = sample().build(r -> null);
        MessageDef extended = sample().extensions().u32("later").build(r -> null);
        assertThat(extended.crcExtra()).isEqualTo(plain.crcExtra());
    }

    @Test
    void crcExtraDependsOnTheNameTypesFieldNamesAndArrayLengths() {
        int base = sample().build(r -> null).crcExtra();
        assertThat(MessageDef.builder(1000, "SAMPLF").u8("a").f32("b").u16("c").chars("d", 3).i32("e").f64("f")
                .u8("g").build(r -> null).crcExtra()).isNotEqualTo(base);
        assertThat(MessageDef.builder(1000, "SAMPLE").u8("a").f32("b").u16("c").chars("d", 4).i32("e").f64("f")
                .u8("g").build(r -> null).crcExtra()).isNotEqualTo(base);
        assertThat(MessageDef.builder(1000, "SAMPLE").i8("a").f32("b").u16("c").chars("d", 3).i32("e").f64("f")
                .u8("g").build(r -> null).crcExtra()).isNotEqualTo(base);
    }

    @Test
    void heartbeatsCrcExtraIsTheWellKnown50() {
        assertThat(Heartbeat.DEF.crcExtra()).isEqualTo(50);
        assertThat(Heartbeat.DEF.baseLength()).isEqualTo(9);
    }

    @Test
    void aPayloadLongerThan255BytesIsRefused() {
        assertThatThrownBy(() -> MessageDef.builder(1002, "TOO_LONG").chars("a", 200).chars("b", 56).build(r -> null))
                .isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void twoDefinitionsWithOneIdAreRefusedByARegistry() {
        MessageDef a = sample().build(r -> null);
        MessageDef b = sample().build(r -> null);
        assertThatThrownBy(() -> MessageRegistry.of(java.util.List.of(a, b)))
                .isInstanceOf(IllegalArgumentException.class);
    }
}
