package org.ardusim.vehicle.param;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The parameter registry: every parameter a vehicle serves, in SITL's index order (AP_Param's order: FORMAT_VERSION first),
 * immutable and shared by all vehicles. Built once from ArduCopter SITL 4.7's reported defaults (the resource
 * {@code sitl-param-defaults.csv}, what that SITL reported at boot) overlaid with {@link KnownParams}, which
 * adds range, unit and doc for the parameters the embedded vehicle acts on (and a few SITL does not list, such
 * as the SR0_* stream rates).
 * Names are 4.7's only: {@code MAV_SYSID} (not SYSID_THISMAV), {@code MAV1_*} stream rates (not SR0_*).
 */
public final class ParamTable {
    private static final ParamTable STANDARD = load();

    private final List<ParamDef> defs;
    private final Map<String, Integer> index;
    private final float[] defaults;

    private ParamTable(List<ParamDef> defs) {
        this.defs = List.copyOf(defs);
        this.index = new HashMap<>(defs.size() * 2);
        this.defaults = new float[defs.size()];
        for (int i = 0; i < defs.size(); i++) {
            index.put(defs.get(i).name(), i);
            defaults[i] = defs.get(i).defaultValue();
        }
    }

    /** The registry of the embedded ArduCopter. */
    public static ParamTable standard() {
        return STANDARD;
    }

    public int size() {
        return defs.size();
    }

    public ParamDef def(int i) {
        return defs.get(i);
    }

    public List<ParamDef> all() {
        return defs;
    }

    /** Index of a parameter by name, or -1. */
    public int indexOf(String name) {
        Integer i = index.get(name);
        return i == null ? -1 : i;
    }

    /** Index of a parameter that must exist (for the vehicle's own lookups at class initialisation). */
    public int require(String name) {
        int i = indexOf(name);
        if (i < 0) {
            throw new IllegalStateException("parameter " + name + " is not in the registry");
        }
        return i;
    }

    /** A fresh copy of all defaults, one float per parameter: a vehicle's value array. */
    public float[] newValues() {
        return defaults.clone();
    }

    private static ParamTable load() {
        Map<String, ParamDef> byName = new LinkedHashMap<>();
        try (InputStream in = ParamTable.class.getResourceAsStream("sitl-param-defaults.csv")) {
            if (in == null) {
                throw new IllegalStateException("sitl-param-defaults.csv missing from the class path");
            }
            BufferedReader r = new BufferedReader(new InputStreamReader(in, StandardCharsets.US_ASCII));
            String line = r.readLine(); // header
            while ((line = r.readLine()) != null) {
                String[] f = line.split(",");
                if (f.length < 3) {
                    continue;
                }
                String name = f[0].trim();
                float v = Float.parseFloat(f[1]);
                int type = Integer.parseInt(f[2].trim());
                byName.put(name, new ParamDef(name, v, -Float.MAX_VALUE, Float.MAX_VALUE, "", "", type, false));
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        for (ParamDef k : KnownParams.ALL) {
            ParamDef sitl = byName.get(k.name());
            // SITL's reported value wins as the default (it is what a GCS sees on SITL), except where the
            // embedded vehicle deliberately differs (KnownParams.OWN_DEFAULTS)
            float def = sitl != null && !KnownParams.OWN_DEFAULTS.contains(k.name()) ? sitl.defaultValue() : k.defaultValue();
            int type = sitl != null ? sitl.type() : k.type();
            byName.put(k.name(), new ParamDef(k.name(), def, k.min(), k.max(), k.unit(), k.doc(), type, true));
        }
        // SITL's own index order (the CSV's order), so that PARAM_REQUEST_READ by index answers as SITL does
        return new ParamTable(new ArrayList<>(byName.values()));
    }
}
