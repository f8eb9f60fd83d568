package org.ardusim.vehicle.param;

import java.util.Locale;

/** Renders docs/params.md from the registry (a test checks the committed file is current). */
public final class ParamDocs {
    private ParamDocs() {
    }

    public static String markdown(ParamTable t) {
        StringBuilder b = new StringBuilder();
        b.append("# Parameters of the embedded vehicle\n\n");
        b.append("Generated from `org.ardusim.vehicle.param.ParamTable` by `ParamDocsTest` "
                + "(regenerate: `mvn -o test -Dtest=ParamDocsTest -Dardusim.regen=true`). Do not edit by hand.\n\n");
        b.append("Every vehicle serves ").append(t.size()).append(" parameters: the full list ArduCopter SITL 4.7 "
                + "reports at boot, with its values as defaults, so a ground station's full download looks like SITL's. "
                + "Names are 4.7's: `MAV_SYSID` (no `SYSID_THISMAV`), `MAV1_*` stream rates (no `SR0_*`). "
                + "PARAM_SET outside the range of a parameter the vehicle acts on is refused: the old value is echoed in "
                + "PARAM_VALUE (ArduPilot stores any value).\n\n");
        b.append("## Parameters the vehicle acts on\n\n| name | default | range | unit | meaning |\n|---|---|---|---|---|\n");
        for (ParamDef d : t.all()) {
            if (d.effective()) {
                b.append("| `").append(d.name()).append("` | ").append(num(d.defaultValue())).append(" | ")
                        .append(range(d)).append(" | ").append(d.unit()).append(" | ").append(d.doc()).append(" |\n");
            }
        }
        b.append("\n## Served for compatibility only (no effect on the simulation)\n\n");
        b.append("Any value is accepted.\n\n| name | default | type |\n|---|---|---|\n");
        for (ParamDef d : t.all()) {
            if (!d.effective()) {
                b.append("| `").append(d.name()).append("` | ").append(num(d.defaultValue())).append(" | ")
                        .append(typeName(d.type())).append(" |\n");
            }
        }
        return b.toString();
    }

    private static String range(ParamDef d) {
        if (d.max() >= 1e9f) {
            return "≥ " + num(d.min());
        }
        return num(d.min()) + " … " + num(d.max());
    }

    static String num(float v) {
        if (v == Math.rint(v) && Math.abs(v) < 1e9) {
            return Long.toString((long) v);
        }
        return String.format(Locale.ROOT, "%.6g", v).replaceAll("0+$", "").replaceAll("\\.$", "");
    }

    private static String typeName(int type) {
        switch (type) {
            case 1: return "UINT8";
            case 2: return "INT8";
            case 3: return "UINT16";
            case 4: return "INT16";
            case 5: return "UINT32";
            case 6: return "INT32";
            case 9: return "REAL32";
            default: return Integer.toString(type);
        }
    }
}
