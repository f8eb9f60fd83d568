/**
 * One record per MAVLink message ArduSim uses (common.xml, plus EKF_STATUS_REPORT and WIND from
 * ardupilotmega.xml), including the extension fields the dronefleet 1.1.11 oracle knows.
 *
 * <p>Convention: the record is named in CamelCase after the message ({@code GLOBAL_POSITION_INT} →
 * {@link org.ardusim.mavlink.messages.GlobalPositionInt}); its components are the XML fields in XML declaration
 * order (base fields, then extensions), named in camelCase; uint8 to int32 are {@code int}, uint32, int64 and
 * uint64 are {@code long} (uint64 as its two's complement bits), char[n] is {@code String}, uint8[n] is
 * {@code byte[]}, 16- and 32-bit integer arrays are {@code int[]}, float[n] is {@code float[]}. Each record has
 * {@code ID} and {@code DEF} (its {@link org.ardusim.mavlink.MessageDef}), a hand-written
 * {@code encode(PayloadWriter)} writing every field in wire order, and {@code static decode(PayloadReader)}.
 * Records with array components override equals, hashCode and toString to compare and show the arrays by
 * content. A new message is one new file here plus one line in {@code StandardMessages}.
 *
 * <p>Imports: {@code org.ardusim.mavlink} (definitions, reader, writer) only.
 */
package org.ardusim.mavlink.messages;
