package org.ardusim.mavlink;

import io.dronefleet.mavlink.MavlinkConnection;
import io.dronefleet.mavlink.annotations.MavlinkFieldInfo;
import io.dronefleet.mavlink.annotations.MavlinkMessageInfo;
import io.dronefleet.mavlink.ardupilotmega.ArdupilotmegaDialect;
import io.dronefleet.mavlink.protocol.MavlinkPacket;
import io.dronefleet.mavlink.protocol.MavlinkPacketReader;
import io.dronefleet.mavlink.serialization.payload.reflection.ReflectionPayloadDeserializer;
import io.dronefleet.mavlink.serialization.payload.reflection.ReflectionPayloadSerializer;
import io.dronefleet.mavlink.util.EnumValue;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.lang.reflect.Constructor;
import java.lang.reflect.Method;
import java.lang.reflect.RecordComponent;
import java.math.BigInteger;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;

/**
 * Test-only bridge to the dronefleet library, the independent oracle for our codec. It maps our message records
 * to dronefleet's message classes by name (record component {@code relativeAlt} ↔ dronefleet getter and builder
 * method {@code relativeAlt}), converting dronefleet's EnumValue, BigInteger and List types to our ints, longs and
 * arrays. Reflection is fine here: none of it is on our production path.
 */
final class Dronefleet {
    private static final String[] PACKAGES = {"common", "minimal", "ardupilotmega"};
    private static final ReflectionPayloadSerializer SERIALIZER = new ReflectionPayloadSerializer();
    private static final ReflectionPayloadDeserializer DESERIALIZER = new ReflectionPayloadDeserializer();
    private static final ArdupilotmegaDialect DIALECT = new ArdupilotmegaDialect();
    private static final BigInteger TWO_64 = BigInteger.ONE.shiftLeft(64);

    private Dronefleet() {
    }

    /** CamelCase class name from a MAVLink message name: GLOBAL_POSITION_INT → GlobalPositionInt. */
    static String className(String mavlinkName) {
        StringBuilder b = new StringBuilder();
        for (String part : mavlinkName.toLowerCase().split("_")) {
            b.append(Character.toUpperCase(part.charAt(0))).append(part.substring(1));
        }
        return b.toString();
    }

    /** camelCase component name from a MAVLink field name: relative_alt → relativeAlt. */
    static String componentName(String fieldName) {
        String c = className(fieldName);
        return Character.toLowerCase(c.charAt(0)) + c.substring(1);
    }

    @SuppressWarnings("unchecked")
    static Class<? extends MavlinkMessage> ourClass(MessageDef def) {
        try {
            return (Class<? extends MavlinkMessage>) Class.forName("org.ardusim.mavlink.messages." + className(def.name()));
        } catch (ClassNotFoundException e) {
            throw new AssertionError("no record for " + def, e);
        }
    }

    static Class<?> theirClass(MessageDef def) {
        for (String p : PACKAGES) {
            try {
                return Class.forName("io.dronefleet.mavlink." + p + "." + className(def.name()));
            } catch (ClassNotFoundException e) {
                // try the next dialect
            }
        }
        throw new AssertionError("dronefleet has no class for " + def);
    }

    static MavlinkMessageInfo info(MessageDef def) {
        return theirClass(def).getAnnotation(MavlinkMessageInfo.class);
    }

    /** The fields dronefleet declares, in its position (XML) order. */
    static List<MavlinkFieldInfo> fieldInfos(MessageDef def) {
        List<Method> getters = getters(theirClass(def));
        List<MavlinkFieldInfo> out = new ArrayList<>();
        for (Method m : getters) {
            out.add(m.getAnnotation(MavlinkFieldInfo.class));
        }
        return out;
    }

    /** dronefleet's annotated getters sorted by position. */
    static List<Method> getters(Class<?> c) {
        List<Method> out = new ArrayList<>();
        for (Method m : c.getDeclaredMethods()) {
            if (m.getAnnotation(MavlinkFieldInfo.class) != null) {
                out.add(m);
            }
        }
        out.sort((a, b) -> Integer.compare(a.getAnnotation(MavlinkFieldInfo.class).position(),
                b.getAnnotation(MavlinkFieldInfo.class).position()));
        return out;
    }

    // ---- random values -------------------------------------------------------------------------------------

    /** A message of {@code def}'s type with every field random within its MAVLink type's range. */
    static MavlinkMessage random(MessageDef def, Random rnd) {
        Class<? extends MavlinkMessage> c = ourClass(def);
        Class<?> their = theirClass(def);
        RecordComponent[] comps = c.getRecordComponents();
        Object[] args = new Object[comps.length];
        for (int i = 0; i < comps.length; i++) {
            FieldDef f = def.fields().get(i);
            boolean enumInDronefleet = EnumValue.class.equals(getter(their, comps[i].getName()).getReturnType());
            args[i] = randomValue(f, enumInDronefleet, rnd);
        }
        return construct(c, args);
    }

    private static Object randomValue(FieldDef f, boolean enumInDronefleet, Random rnd) {
        int n = f.arrayLength();
        if (n > 0) {
            switch (f.type()) {
                case CHAR: {
                    int len = rnd.nextInt(n + 1);
                    StringBuilder b = new StringBuilder();
                    for (int i = 0; i < len; i++) {
                        b.append((char) (32 + rnd.nextInt(95)));
                    }
                    return b.toString();
                }
                case UINT8:
                case INT8: {
                    byte[] a = new byte[n];
                    rnd.nextBytes(a);
                    return a;
                }
                case FLOAT: {
                    float[] a = new float[n];
                    for (int i = 0; i < n; i++) {
                        a[i] = randomFloat(rnd);
                    }
                    return a;
                }
                default: {
                    int[] a = new int[n];
                    for (int i = 0; i < n; i++) {
                        a[i] = ((Number) randomScalar(f.type(), false, rnd)).intValue();
                    }
                    return a;
                }
            }
        }
        return randomScalar(f.type(), enumInDronefleet, rnd);
    }

    private static Object randomScalar(FieldType t, boolean enumInDronefleet, Random rnd) {
        // dronefleet keeps enum and bitmask values in an int: keep 32- and 64-bit ones within 0..2^31-1
        switch (t) {
            case UINT8: return rnd.nextInt(256);
            case INT8: return rnd.nextInt(256) - 128;
            case UINT16: return rnd.nextInt(65536);
            case INT16: return rnd.nextInt(65536) - 32768;
            case INT32: return enumInDronefleet ? rnd.nextInt(Integer.MAX_VALUE) : rnd.nextInt();
            case UINT32: return enumInDronefleet ? (long) rnd.nextInt(Integer.MAX_VALUE) : rnd.nextLong() & 0xFFFFFFFFL;
            case UINT64:
            case INT64: return enumInDronefleet ? (long) rnd.nextInt(Integer.MAX_VALUE) : rnd.nextLong();
            case FLOAT: return randomFloat(rnd);
            case DOUBLE: {
                double d;
                do {
                    d = Double.longBitsToDouble(rnd.nextLong());
                } while (Double.isNaN(d));
                return d;
            }
            default: throw new IllegalArgumentException(t.toString());
        }
    }

    /** Any float but NaN (whose payload bits a library may canonicalise). */
    static float randomFloat(Random rnd) {
        float f;
        do {
            f = Float.intBitsToFloat(rnd.nextInt());
        } while (Float.isNaN(f));
        return f;
    }

    // ---- conversions ---------------------------------------------------------------------------------------

    static MavlinkMessage construct(Class<? extends MavlinkMessage> c, Object[] args) {
        RecordComponent[] comps = c.getRecordComponents();
        Class<?>[] types = new Class<?>[comps.length];
        for (int i = 0; i < comps.length; i++) {
            types[i] = comps[i].getType();
        }
        try {
            Constructor<? extends MavlinkMessage> k = c.getDeclaredConstructor(types);
            return k.newInstance(args);
        } catch (ReflectiveOperationException e) {
            throw new AssertionError(e);
        }
    }

    private static Method getter(Class<?> their, String name) {
        try {
            return their.getMethod(name);
        } catch (NoSuchMethodException e) {
            throw new AssertionError(their.getSimpleName() + " has no field " + name, e);
        }
    }

    /** Builds the dronefleet message holding the same values as ours. */
    static Object toTheirs(MavlinkMessage ours) {
        Class<?> their = theirClass(ours.def());
        try {
            Object builder = their.getMethod("builder").invoke(null);
            for (RecordComponent rc : ours.getClass().getRecordComponents()) {
                Object v = rc.getAccessor().invoke(ours);
                Class<?> gt = getter(their, rc.getName()).getReturnType();
                Object converted = toTheirValue(v, gt, componentElementIsFloat(rc));
                builder.getClass().getMethod(rc.getName(), gt).invoke(builder, converted);
            }
            return builder.getClass().getMethod("build").invoke(builder);
        } catch (ReflectiveOperationException e) {
            throw new AssertionError(e);
        }
    }

    private static boolean componentElementIsFloat(RecordComponent rc) {
        return rc.getType() == float[].class;
    }

    private static Object toTheirValue(Object v, Class<?> theirType, boolean floats) {
        if (theirType == EnumValue.class) {
            return EnumValue.create(((Number) v).intValue());
        }
        if (theirType == BigInteger.class) {
            long l = (Long) v;
            BigInteger b = BigInteger.valueOf(l);
            return l < 0 ? b.add(TWO_64) : b;
        }
        if (theirType == List.class) {
            List<Object> list = new ArrayList<>();
            if (floats) {
                for (float f : (float[]) v) {
                    list.add(f);
                }
            } else {
                for (int i : (int[]) v) {
                    list.add(i);
                }
            }
            return list;
        }
        return v;
    }

    /** Builds our record holding the values of a dronefleet message. */
    static MavlinkMessage toOurs(Object theirs, Class<? extends MavlinkMessage> c) {
        RecordComponent[] comps = c.getRecordComponents();
        Object[] args = new Object[comps.length];
        try {
            for (int i = 0; i < comps.length; i++) {
                Object v = theirs.getClass().getMethod(comps[i].getName()).invoke(theirs);
                args[i] = toOurValue(v, comps[i].getType());
            }
        } catch (ReflectiveOperationException e) {
            throw new AssertionError(e);
        }
        return construct(c, args);
    }

    private static Object toOurValue(Object v, Class<?> ourType) {
        if (v instanceof EnumValue<?> e) {
            return ourType == long.class ? (Object) (long) e.value() : (Object) e.value();
        }
        if (v instanceof BigInteger b) {
            return b.longValue();
        }
        if (v instanceof List<?> list) {
            if (ourType == float[].class) {
                float[] a = new float[list.size()];
                for (int i = 0; i < a.length; i++) {
                    a[i] = (Float) list.get(i);
                }
                return a;
            }
            int[] a = new int[list.size()];
            for (int i = 0; i < a.length; i++) {
                a[i] = ((Number) list.get(i)).intValue();
            }
            return a;
        }
        if (v instanceof Integer i && ourType == long.class) {
            return (long) i;
        }
        return v;
    }

    // ---- frames --------------------------------------------------------------------------------------------

    /**
     * dronefleet's unsigned MAVLink 2 frame for a message, as it sends it: dronefleet 1.1.11 does not truncate
     * trailing zero payload bytes.
     */
    static byte[] frameV2Untruncated(Object theirs, int seq, int sys, int comp) {
        MavlinkMessageInfo mi = theirs.getClass().getAnnotation(MavlinkMessageInfo.class);
        byte[] payload = SERIALIZER.serialize(theirs);
        return MavlinkPacket.createUnsignedMavlink2Packet(seq, sys, comp, mi.id(), mi.crc(), payload).getRawBytes();
    }

    /**
     * dronefleet's unsigned MAVLink 2 frame for a message, its payload truncated as the spec requires (trailing
     * zero bytes removed, never the first): dronefleet serialises the payload and builds header and checksum.
     */
    static byte[] frameV2(Object theirs, int seq, int sys, int comp) {
        MavlinkMessageInfo mi = theirs.getClass().getAnnotation(MavlinkMessageInfo.class);
        byte[] payload = truncated(SERIALIZER.serialize(theirs));
        return MavlinkPacket.createUnsignedMavlink2Packet(seq, sys, comp, mi.id(), mi.crc(), payload).getRawBytes();
    }

    /** The payload without its trailing zero bytes, keeping at least one byte (MAVLink 2 truncation). */
    static byte[] truncated(byte[] payload) {
        int n = payload.length;
        while (n > 1 && payload[n - 1] == 0) {
            n--;
        }
        return java.util.Arrays.copyOf(payload, n);
    }

    /**
     * dronefleet's MAVLink 1 frame for a message, its payload cut to the base fields (dronefleet 1.1.11 would put
     * the extension fields in a MAVLink 1 frame too, which MAVLink 1 receivers reject for its length).
     */
    static byte[] frameV1(Object theirs, int seq, int sys, int comp, int baseLength) {
        MavlinkMessageInfo mi = theirs.getClass().getAnnotation(MavlinkMessageInfo.class);
        byte[] payload = java.util.Arrays.copyOf(SERIALIZER.serialize(theirs), baseLength);
        return MavlinkPacket.createMavlink1Packet(seq, sys, comp, mi.id(), mi.crc(), payload).getRawBytes();
    }

    /** dronefleet's signed MAVLink 2 frame (link id, timestamp and a key of its own). */
    static byte[] frameV2Signed(Object theirs, int seq, int sys, int comp, int linkId, long timestamp, byte[] key) {
        MavlinkMessageInfo mi = theirs.getClass().getAnnotation(MavlinkMessageInfo.class);
        byte[] payload = truncated(SERIALIZER.serialize(theirs));
        return MavlinkPacket.createSignedMavlink2Packet(seq, sys, comp, mi.id(), mi.crc(), payload, linkId, timestamp,
                key).getRawBytes();
    }

    /** The messages dronefleet reads from a byte stream, in order (frames it cannot read are skipped). */
    static List<io.dronefleet.mavlink.MavlinkMessage<?>> read(byte[] stream) {
        MavlinkConnection c = MavlinkConnection.builder(new ByteArrayInputStream(stream), new ByteArrayOutputStream())
                .defaultDialect(DIALECT)
                .build();
        List<io.dronefleet.mavlink.MavlinkMessage<?>> out = new ArrayList<>();
        try {
            io.dronefleet.mavlink.MavlinkMessage<?> m;
            while ((m = c.next()) != null) {
                out.add(m);
            }
        } catch (java.io.EOFException e) {
            // end of the stream
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return out;
    }

    /** What dronefleet reads from one frame: its header fields and its decoded payload object. */
    record Read(int version, int seq, int sysId, int compId, Object payload) {
    }

    /**
     * The one frame dronefleet reads from {@code frame}, through its own packet reader, checksum check and
     * reflection deserializer (what MavlinkConnection does, without building a connection per frame); fails
     * when the frame is not exactly one good frame.
     */
    static Read readOne(byte[] frame) {
        try {
            MavlinkPacket p = new MavlinkPacketReader(new ByteArrayInputStream(frame)).next();
            if (p == null || p.getRawBytes().length != frame.length) {
                throw new AssertionError("dronefleet did not read the frame as one whole frame");
            }
            Class<?> c = DIALECT.resolve(p.getMessageId());
            if (c == null) {
                throw new AssertionError("dronefleet does not know message " + p.getMessageId());
            }
            if (!p.validateCrc(c.getAnnotation(MavlinkMessageInfo.class).crc())) {
                throw new AssertionError("dronefleet rejects the checksum");
            }
            return new Read(p.isMavlink2() ? 2 : 1, p.getSequence(), p.getSystemId(), p.getComponentId(),
                    DESERIALIZER.deserialize(p.getPayload(), c));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
