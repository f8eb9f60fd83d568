package org.ardusim.sitl;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Collectors;

/**
 * The command line and port plan of SITL instance i (pure functions, unit-tested). Instance i serves MAVLink
 * on TCP {@code basePort + 10·i} (SERIAL0, the port SITL waits on before simulating), and uses the two
 * following ports for SERIAL1/2; system id i+1.
 *
 * <p>ArduPilot adds 10·I to its ports only while they are at their defaults (AP_HAL_SITL/SITL_cmdline.cpp:
 * {@code -I} shifts the base port, the RC input port and the simulator ports when they were not given); a
 * {@code --base-port} after {@code -I} is taken as it is. So with another base port each instance gets its own
 * {@code --base-port B + 10·i}, and its UDP RC input port moves with it ({@code --rc-in-port B + 10·i + 5}), so
 * that every port an instance opens lies inside the caller's range.
 */
public final class SitlCommandLine {
    private SitlCommandLine() {
    }

    /** The MAVLink TCP port of instance i. */
    public static int port(SitlOptions o, int i) {
        return o.basePort() + 10 * i;
    }

    /** The UDP port instance i reads RC input on: SITL's own 5501 + 10·i at the default base, else port + 5. */
    public static int rcinPort(SitlOptions o, int i) {
        return o.basePort() == SitlOptions.SITL_BASE_PORT ? 5501 + 10 * i : port(o, i) + 5;
    }

    /** Every TCP port instance i binds (SERIAL0..2), for a port-in-use check. */
    public static List<Integer> portsOf(SitlOptions o, int i) {
        int p = port(o, i);
        return List.of(p, p + 2, p + 3);
    }

    /** The parameters written to instance i's own override file (after the shared defaults). */
    public static Map<String, Double> overridesOf(SitlOptions o, int i) {
        Map<String, Double> m = new TreeMap<>();
        m.put("SIM_WIND_SPD", o.windSpeedMps());
        m.put("SIM_WIND_DIR", o.windDirDeg());
        m.put("LOG_BACKEND_TYPE", o.logging() ? 1.0 : 0.0);
        if (!o.sysidFlag()) {
            m.put("SYSID_THISMAV", (double) (i + 1));
        }
        m.putAll(o.overrides());
        return m;
    }

    /** The text of instance i's override file. */
    public static String overrideFileText(SitlOptions o, int i) {
        return overridesOf(o, i).entrySet().stream()
                .map(e -> String.format(Locale.ROOT, "%-16s %s", e.getKey(), fmt(e.getValue())))
                .collect(Collectors.joining("\n", "# ArduSim overrides for UAV " + i + "\n", "\n"));
    }

    private static String fmt(double v) {
        return v == Math.rint(v) && Math.abs(v) < 1e15 ? Long.toString((long) v) : Double.toString(v);
    }

    /**
     * The argument vector (no shell) for instance i: {@code builtInDefaults} (ArduSim's parameters, null for none)
     * first in {@code --defaults}, then the options' files, then its own {@code overrideFile}.
     * SITL is started directly by the JVM: it exits silently when its parent does.
     */
    public static List<String> command(SitlOptions o, int i, Path builtInDefaults, Path overrideFile) {
        List<String> c = new ArrayList<>();
        c.add(o.binary().toString());
        c.add("-S");
        c.add("--model");
        c.add("+");
        c.add("--speedup");
        c.add(fmt(o.speedup()));
        c.add("--home");
        c.add(o.home(i).arg());
        c.add("-I");
        c.add(Integer.toString(i));
        if (o.basePort() != SitlOptions.SITL_BASE_PORT) {
            c.add("--base-port");   // after -I: taken exactly, so each instance names its own
            c.add(Integer.toString(port(o, i)));
            c.add("--rc-in-port");
            c.add(Integer.toString(rcinPort(o, i)));
        }
        if (o.sysidFlag()) {
            c.add("--sysid");
            c.add(Integer.toString(i + 1));
        }
        List<String> defaults = new ArrayList<>();
        if (builtInDefaults != null) {
            defaults.add(builtInDefaults.toAbsolutePath().toString());
        }
        for (Path p : o.defaultsFiles()) {
            defaults.add(p.toAbsolutePath().toString());
        }
        defaults.add(overrideFile.toAbsolutePath().toString());
        c.add("--defaults");
        c.add(String.join(",", defaults));
        return c;
    }
}
