package org.ardusim.mavlink;

import java.util.ArrayList;
import java.util.Collections;
import java.util.Comparator;
import java.util.List;

/**
 * A message's definition: id, name and fields in XML order. From it follow the wire order (base fields
 * sorted by element size, largest first, stable; extensions after them in XML order), the payload lengths
 * and CRC_EXTRA, so none of them is typed in by hand.
 */
public final class MessageDef {
    private final int id;
    private final String name;
    private final List<FieldDef> xmlOrder;
    private final List<FieldDef> wireOrder;
    private final int baseLength;
    private final int maxLength;
    private final int crcExtra;
    private final Decoder decoder;

    /** Turns a payload into a message object. */
    @FunctionalInterface
    public interface Decoder {
        MavlinkMessage decode(PayloadReader reader);
    }

    private MessageDef(int id, String name, List<FieldDef> fields, Decoder decoder) {
        if (id < 0 || id > 0xFFFFFF) {
            throw new IllegalArgumentException("message id out of range: " + id);
        }
        this.id = id;
        this.name = name;
        this.xmlOrder = List.copyOf(fields);
        this.decoder = decoder;
        List<FieldDef> base = new ArrayList<>();
        List<FieldDef> ext = new ArrayList<>();
        for (FieldDef f : fields) {
            (f.extension() ? ext : base).add(f);
        }
        base.sort(Comparator.comparingInt((FieldDef f) -> f.type().size()).reversed());
        List<FieldDef> wire = new ArrayList<>(base);
        wire.addAll(ext);
        this.wireOrder = Collections.unmodifiableList(wire);
        this.baseLength = base.stream().mapToInt(FieldDef::wireSize).sum();
        this.maxLength = baseLength + ext.stream().mapToInt(FieldDef::wireSize).sum();
        if (maxLength > 255) {
            throw new IllegalArgumentException(name + ": payload longer than 255 bytes");
        }
        int crc = Crc.accumulate(name + " ", Crc.INITIAL);
        for (FieldDef f : base) {
            crc = Crc.accumulate(f.type().xmlName() + " ", crc);
            crc = Crc.accumulate(f.name() + " ", crc);
            if (f.arrayLength() > 0) {
                crc = Crc.accumulate(f.arrayLength(), crc);
            }
        }
        this.crcExtra = (crc & 0xFF) ^ (crc >>> 8);
    }

    public static Builder builder(int id, String name) {
        return new Builder(id, name);
    }

    public int id() {
        return id;
    }

    public String name() {
        return name;
    }

    public List<FieldDef> fields() {
        return xmlOrder;
    }

    public List<FieldDef> wireOrder() {
        return wireOrder;
    }

    /** Payload length without extensions: what MAVLink 1 carries. */
    public int baseLength() {
        return baseLength;
    }

    /** Payload length with every extension field. */
    public int maxLength() {
        return maxLength;
    }

    public int crcExtra() {
        return crcExtra;
    }

    public Decoder decoder() {
        return decoder;
    }

    @Override
    public String toString() {
        return name + "(" + id + ")";
    }

    /** Collects fields in XML order; {@link #extensions()} marks where the extension fields begin. */
    public static final class Builder {
        private final int id;
        private final String name;
        private final List<FieldDef> fields = new ArrayList<>();
        private boolean inExtensions;

        private Builder(int id, String name) {
            this.id = id;
            this.name = name;
        }

        public Builder field(String fieldName, FieldType type) {
            return array(fieldName, type, 0);
        }

        public Builder array(String fieldName, FieldType type, int length) {
            fields.add(new FieldDef(fieldName, type, length, inExtensions));
            return this;
        }

        public Builder u8(String n) { return field(n, FieldType.UINT8); }
        public Builder i8(String n) { return field(n, FieldType.INT8); }
        public Builder u16(String n) { return field(n, FieldType.UINT16); }
        public Builder i16(String n) { return field(n, FieldType.INT16); }
        public Builder u32(String n) { return field(n, FieldType.UINT32); }
        public Builder i32(String n) { return field(n, FieldType.INT32); }
        public Builder u64(String n) { return field(n, FieldType.UINT64); }
        public Builder i64(String n) { return field(n, FieldType.INT64); }
        public Builder f32(String n) { return field(n, FieldType.FLOAT); }
        public Builder f64(String n) { return field(n, FieldType.DOUBLE); }
        public Builder chars(String n, int length) { return array(n, FieldType.CHAR, length); }

        /** Every field declared after this call is an extension field. */
        public Builder extensions() {
            inExtensions = true;
            return this;
        }

        public MessageDef build(Decoder decoder) {
            return new MessageDef(id, name, fields, decoder);
        }
    }
}
