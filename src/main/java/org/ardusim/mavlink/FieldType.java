package org.ardusim.mavlink;

/** The primitive types a MAVLink field can have, with their wire size and the name the XML uses. */
public enum FieldType {
    UINT64("uint64_t", 8), INT64("int64_t", 8), DOUBLE("double", 8),
    UINT32("uint32_t", 4), INT32("int32_t", 4), FLOAT("float", 4),
    UINT16("uint16_t", 2), INT16("int16_t", 2),
    UINT8("uint8_t", 1), INT8("int8_t", 1), CHAR("char", 1);

    private final String xmlName;
    private final int size;

    FieldType(String xmlName, int size) {
        this.xmlName = xmlName;
        this.size = size;
    }

    /** The type's name as MAVLink XML spells it and as CRC_EXTRA hashes it ({@code uint8_t_mavlink_version} hashes as {@code uint8_t}). */
    public String xmlName() {
        return xmlName;
    }

    /** Bytes per element on the wire. */
    public int size() {
        return size;
    }
}
