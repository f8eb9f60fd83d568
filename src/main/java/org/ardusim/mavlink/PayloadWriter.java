package org.ardusim.mavlink;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.nio.ByteOrder;

/**
 * Writes payload fields little-endian, one after another, into a caller's byte array. One instance is
 * reused for every message a thread encodes: nothing is allocated per message.
 */
public final class PayloadWriter {
    private static final VarHandle SHORT = MethodHandles.byteArrayViewVarHandle(short[].class, ByteOrder.LITTLE_ENDIAN);
    private static final VarHandle INT = MethodHandles.byteArrayViewVarHandle(int[].class, ByteOrder.LITTLE_ENDIAN);
    private static final VarHandle LONG = MethodHandles.byteArrayViewVarHandle(long[].class, ByteOrder.LITTLE_ENDIAN);

    private byte[] buf;
    private int start;
    private int pos;

    /** Points the writer at {@code buf[off..]}. */
    public PayloadWriter reset(byte[] target, int off) {
        this.buf = target;
        this.start = off;
        this.pos = off;
        return this;
    }

    /** Bytes written since the last {@link #reset}. */
    public int length() {
        return pos - start;
    }

    public PayloadWriter u8(int v) {
        buf[pos++] = (byte) v;
        return this;
    }

    public PayloadWriter i8(int v) {
        return u8(v);
    }

    public PayloadWriter u16(int v) {
        SHORT.set(buf, pos, (short) v);
        pos += 2;
        return this;
    }

    public PayloadWriter i16(int v) {
        return u16(v);
    }

    public PayloadWriter i32(int v) {
        INT.set(buf, pos, v);
        pos += 4;
        return this;
    }

    public PayloadWriter u32(long v) {
        return i32((int) v);
    }

    public PayloadWriter i64(long v) {
        LONG.set(buf, pos, v);
        pos += 8;
        return this;
    }

    public PayloadWriter u64(long v) {
        return i64(v);
    }

    public PayloadWriter f32(float v) {
        return i32(Float.floatToRawIntBits(v));
    }

    public PayloadWriter f64(double v) {
        return i64(Double.doubleToRawLongBits(v));
    }

    /** A char[len] field: the string's characters (ASCII), cut at {@code len}, NUL-padded. */
    public PayloadWriter chars(String s, int len) {
        int n = s == null ? 0 : Math.min(s.length(), len);
        for (int i = 0; i < n; i++) {
            buf[pos + i] = (byte) s.charAt(i);
        }
        for (int i = n; i < len; i++) {
            buf[pos + i] = 0;
        }
        pos += len;
        return this;
    }

    /** A uint8[len] or int8[len] field; a null or short array is padded with zeros. */
    public PayloadWriter bytes(byte[] a, int len) {
        int n = a == null ? 0 : Math.min(a.length, len);
        if (n > 0) {
            System.arraycopy(a, 0, buf, pos, n);
        }
        for (int i = n; i < len; i++) {
            buf[pos + i] = 0;
        }
        pos += len;
        return this;
    }

    /** A uint16[len] or int16[len] field. */
    public PayloadWriter u16s(int[] a, int len) {
        for (int i = 0; i < len; i++) {
            u16(a != null && i < a.length ? a[i] : 0);
        }
        return this;
    }

    /** A uint32[len] or int32[len] field (values as int, two's complement). */
    public PayloadWriter i32s(int[] a, int len) {
        for (int i = 0; i < len; i++) {
            i32(a != null && i < a.length ? a[i] : 0);
        }
        return this;
    }

    /** A float[len] field. */
    public PayloadWriter f32s(float[] a, int len) {
        for (int i = 0; i < len; i++) {
            f32(a != null && i < a.length ? a[i] : 0f);
        }
        return this;
    }
}
