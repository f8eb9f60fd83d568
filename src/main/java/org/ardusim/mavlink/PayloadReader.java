package org.ardusim.mavlink;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;

/**
 * Reads payload fields little-endian, in wire order, from a buffer whose bytes past the received length
 * are zero (MAVLink 2 truncation, and extensions a MAVLink 1 sender never sends, read as zero).
 */
public final class PayloadReader {
    private static final VarHandle SHORT = MethodHandles.byteArrayViewVarHandle(short[].class, ByteOrder.LITTLE_ENDIAN);
    private static final VarHandle INT = MethodHandles.byteArrayViewVarHandle(int[].class, ByteOrder.LITTLE_ENDIAN);
    private static final VarHandle LONG = MethodHandles.byteArrayViewVarHandle(long[].class, ByteOrder.LITTLE_ENDIAN);

    private byte[] buf;
    private int pos;

    public PayloadReader reset(byte[] source, int off) {
        this.buf = source;
        this.pos = off;
        return this;
    }

    public int u8() {
        return buf[pos++] & 0xFF;
    }

    public int i8() {
        return buf[pos++];
    }

    public int u16() {
        return i16() & 0xFFFF;
    }

    public int i16() {
        short v = (short) SHORT.get(buf, pos);
        pos += 2;
        return v;
    }

    public int i32() {
        int v = (int) INT.get(buf, pos);
        pos += 4;
        return v;
    }

    public long u32() {
        return i32() & 0xFFFFFFFFL;
    }

    public long i64() {
        long v = (long) LONG.get(buf, pos);
        pos += 8;
        return v;
    }

    public long u64() {
        return i64();
    }

    public float f32() {
        return Float.intBitsToFloat(i32());
    }

    public double f64() {
        return Double.longBitsToDouble(i64());
    }

    /** A char[len] field up to its first NUL. */
    public String chars(int len) {
        int n = 0;
        while (n < len && buf[pos + n] != 0) {
            n++;
        }
        String s = new String(buf, pos, n, StandardCharsets.ISO_8859_1);
        pos += len;
        return s;
    }

    public byte[] bytes(int len) {
        byte[] a = new byte[len];
        System.arraycopy(buf, pos, a, 0, len);
        pos += len;
        return a;
    }

    public int[] u16s(int len) {
        int[] a = new int[len];
        for (int i = 0; i < len; i++) {
            a[i] = u16();
        }
        return a;
    }

    public int[] i16s(int len) {
        int[] a = new int[len];
        for (int i = 0; i < len; i++) {
            a[i] = i16();
        }
        return a;
    }

    public int[] i32s(int len) {
        int[] a = new int[len];
        for (int i = 0; i < len; i++) {
            a[i] = i32();
        }
        return a;
    }

    public float[] f32s(int len) {
        float[] a = new float[len];
        for (int i = 0; i < len; i++) {
            a[i] = f32();
        }
        return a;
    }
}
