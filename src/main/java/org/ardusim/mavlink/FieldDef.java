package org.ardusim.mavlink;

/**
 * One field of a message definition, as the XML declares it.
 *
 * @param name        the XML field name ({@code time_boot_ms})
 * @param type        element type
 * @param arrayLength 0 for a scalar, else the number of elements
 * @param extension   true for fields after {@code <extensions/>}: MAVLink 2 only, excluded from CRC_EXTRA
 */
public record FieldDef(String name, FieldType type, int arrayLength, boolean extension) {
    public FieldDef {
        if (arrayLength < 0 || arrayLength > 255) {
            throw new IllegalArgumentException("array length out of range: " + arrayLength);
        }
    }

    /** Bytes this field occupies on the wire. */
    public int wireSize() {
        return type.size() * Math.max(1, arrayLength);
    }
}
