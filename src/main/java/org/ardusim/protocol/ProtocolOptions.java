package org.ardusim.protocol;

import com.google.gson.JsonElement;
import com.google.gson.JsonObject;
import java.util.Set;

/**
 * Reads a protocol's JSON options ({@code protocol.options}) for {@link Protocol#configure}: unknown names are
 * refused with the list of known ones, and every bad value with one line naming the option
 * ({@code spacingM must be 2..1000, got 0}).
 */
public final class ProtocolOptions {
    private final JsonObject o;

    public ProtocolOptions(JsonObject o, Set<String> known) {
        this.o = o == null ? new JsonObject() : o;
        for (String k : this.o.keySet()) {
            if (!known.contains(k)) {
                throw new IllegalArgumentException("unknown option " + k + " (known: "
                        + String.join(", ", new java.util.TreeSet<>(known)) + ")");
            }
        }
    }

    /** A number within [min, max], or the default when absent. */
    public double number(String name, double dflt, double min, double max) {
        if (!o.has(name)) {
            return dflt;
        }
        JsonElement e = o.get(name);
        double v;
        try {
            v = e.getAsDouble();
        } catch (RuntimeException ex) {
            throw new IllegalArgumentException(name + " must be a number, got " + e);
        }
        if (!(v >= min && v <= max)) {
            throw new IllegalArgumentException(name + " must be " + fmt(min) + ".." + fmt(max) + ", got " + fmt(v));
        }
        return v;
    }

    /** A string, or the default when absent. */
    public String string(String name, String dflt) {
        if (!o.has(name)) {
            return dflt;
        }
        JsonElement e = o.get(name);
        if (!e.isJsonPrimitive()) {
            throw new IllegalArgumentException(name + " must be a string, got " + e);
        }
        return e.getAsString();
    }

    /** {@code true} or {@code false}, or the default when absent. */
    public boolean bool(String name, boolean dflt) {
        if (!o.has(name)) {
            return dflt;
        }
        String s = o.get(name).getAsString();
        if (!s.equals("true") && !s.equals("false")) {
            throw new IllegalArgumentException(name + " must be true or false, got " + o.get(name));
        }
        return Boolean.parseBoolean(s);
    }

    private static String fmt(double v) {
        return v == Math.rint(v) && Math.abs(v) < 1e15 ? String.valueOf((long) v) : String.valueOf(v);
    }
}
