package org.ardusim.bench;

import java.lang.management.ManagementFactory;
import java.util.ArrayList;
import java.util.Collection;
import java.util.Collections;
import java.util.List;
import java.util.Locale;
import org.openjdk.jmh.profile.GCProfiler;
import org.openjdk.jmh.results.BenchmarkResult;
import org.openjdk.jmh.results.IterationResult;
import org.openjdk.jmh.results.RunResult;
import org.openjdk.jmh.runner.Runner;
import org.openjdk.jmh.runner.RunnerException;
import org.openjdk.jmh.runner.options.CommandLineOptionException;
import org.openjdk.jmh.runner.options.CommandLineOptions;
import org.openjdk.jmh.runner.options.Options;
import org.openjdk.jmh.runner.options.OptionsBuilder;
import org.openjdk.jmh.runner.options.TimeValue;

/**
 * Runs {@link MavlinkCodecBenchmark} (JMH, with the GC profiler for bytes allocated per message) and
 * {@link MavlinkCpuTimeBench} (thread CPU time, interleaved rounds: robust on a shared machine) and prints, per
 * message and operation, ns/message of ours and of dronefleet, their ratio, and bytes allocated per message. Extra
 * arguments are JMH's own (for example {@code -wi 5 -i 10}) and override the defaults below.
 */
public final class MavlinkBench {
    /** Ours must be at least this many times faster than dronefleet, for encode and for decode. */
    static final double TARGET_RATIO = 40.0;

    private MavlinkBench() {
    }

    public static void main(String[] args) throws RunnerException, CommandLineOptionException {
        Options cli = new CommandLineOptions(args);
        OptionsBuilder builder = new OptionsBuilder();
        if (cli.getIncludes().isEmpty()) {
            builder.include(MavlinkCodecBenchmark.class.getName() + "\\.");
        }
        // defaults for what the command line leaves unset (an OptionsBuilder's own values beat its parent's)
        if (!cli.getForkCount().hasValue()) {
            builder.forks(1);
        }
        if (!cli.getWarmupIterations().hasValue()) {
            builder.warmupIterations(3);
        }
        if (!cli.getWarmupTime().hasValue()) {
            builder.warmupTime(TimeValue.milliseconds(400));
        }
        if (!cli.getMeasurementIterations().hasValue()) {
            builder.measurementIterations(6);
        }
        if (!cli.getMeasurementTime().hasValue()) {
            builder.measurementTime(TimeValue.milliseconds(400));
        }
        if (!cli.getJvmArgsAppend().hasValue()) {
            builder.jvmArgsAppend("-Xms256m", "-Xmx256m");
        }
        Options opts = builder.addProfiler(GCProfiler.class).parent(cli).build();
        double loadBefore = ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage();
        String cpuReport = cli.getIncludes().isEmpty() ? new MavlinkCpuTimeBench().run() : "";
        Collection<RunResult> results = new Runner(opts).run();
        double loadAfter = ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage();
        System.out.println();
        System.out.print(report(results));
        System.out.println();
        System.out.print(cpuReport);
        System.out.printf(Locale.ROOT, "machine: %d CPUs, %s; 1-minute load average %.2f before, %.2f after "
                        + "(other processes' load inflates every figure, dronefleet's allocation-heavy path most)%n",
                Runtime.getRuntime().availableProcessors(), System.getProperty("java.vm.name") + " "
                        + System.getProperty("java.version"), loadBefore, loadAfter);
    }

    static String report(Collection<RunResult> results) {
        StringBuilder b = new StringBuilder();
        b.append("MAVLink codec: ns per message, median of the measurement iterations (mean in brackets), "
                + "ours vs dronefleet 1.1.11\n");
        b.append(String.format(Locale.ROOT, "%-20s %-7s %16s %20s %8s %20s %8s %11s %9s%n", "message", "op",
                "ours ns", "dronefleet ns", "ratio", "df packet ns", "ratio", "ours B/msg", "df B/msg"));
        List<String> failures = new ArrayList<>();
        int unchecked = 0;
        for (String msg : new String[] {"GLOBAL_POSITION_INT", "COMMAND_LONG"}) {
            for (String op : new String[] {"Encode", "Decode"}) {
                RunResult ours = find(results, "ours" + op, msg);
                RunResult conn = find(results, "dronefleet" + op, msg);
                RunResult packet = find(results, "dronefleetPacket" + op, msg);
                if (ours == null) {
                    continue;
                }
                double o = median(ours);
                double c = median(conn);
                double p = median(packet);
                b.append(String.format(Locale.ROOT, "%-20s %-7s %16s %20s %7.0fx %20s %7.0fx %11s %9s%n", msg,
                        op.toLowerCase(Locale.ROOT), score(ours), score(conn), c / o, score(packet), p / o,
                        alloc(ours), alloc(conn)));
                if (conn == null || packet == null) {
                    unchecked++;
                } else if (!(c / o >= TARGET_RATIO) || !(p / o >= TARGET_RATIO)) {
                    failures.add(msg + " " + op.toLowerCase(Locale.ROOT));
                }
            }
            RunResult parse = find(results, "oursParseOnly", msg);
            if (parse != null) {
                b.append(String.format(Locale.ROOT, "%-20s %-7s %16s %20s %8s %20s %8s %11s%n", msg, "frame",
                        score(parse), "", "", "", "", alloc(parse)));
            }
        }
        b.append("(ratio = dronefleet / ours; 'df packet' = dronefleet's packet + reflection serializer classes "
                + "without MavlinkConnection;\n 'frame' = our parser delivering the frame without decoding it; "
                + "B/msg = bytes allocated per message, JMH gc.alloc.rate.norm; df = dronefleet's MavlinkConnection)\n");
        if (!failures.isEmpty()) {
            b.append(String.format(Locale.ROOT, "target: ours >= %.0fx faster: NOT MET for %s%n", TARGET_RATIO, failures));
        } else if (unchecked > 0) {
            b.append("target: not checked (dronefleet not measured for every row in this run)\n");
        } else {
            b.append(String.format(Locale.ROOT, "target: ours >= %.0fx faster for encode and decode: MET%n", TARGET_RATIO));
        }
        return b.toString();
    }

    private static RunResult find(Collection<RunResult> results, String method, String message) {
        for (RunResult r : results) {
            String name = r.getParams().getBenchmark();
            if (name.endsWith("." + method) && message.equals(r.getParams().getParam("message"))) {
                return r;
            }
        }
        return null;
    }

    /** The median of the measurement iterations: a noisy shared machine disturbs a few of them a lot. */
    static double median(RunResult r) {
        if (r == null) {
            return Double.NaN;
        }
        List<Double> scores = new ArrayList<>();
        for (BenchmarkResult br : r.getBenchmarkResults()) {
            for (IterationResult ir : br.getIterationResults()) {
                scores.add(ir.getPrimaryResult().getScore());
            }
        }
        Collections.sort(scores);
        int n = scores.size();
        return n == 0 ? Double.NaN : n % 2 == 1 ? scores.get(n / 2) : (scores.get(n / 2 - 1) + scores.get(n / 2)) / 2;
    }

    private static String score(RunResult r) {
        if (r == null) {
            return "-";
        }
        return String.format(Locale.ROOT, "%.1f (%.1f)", median(r), r.getPrimaryResult().getScore());
    }

    @SuppressWarnings("rawtypes") // JMH's secondary results are a Map<String, Result> of the raw type
    private static String alloc(RunResult r) {
        if (r == null) {
            return "-";
        }
        for (var e : r.getSecondaryResults().entrySet()) {
            if (e.getKey().endsWith("gc.alloc.rate.norm")) {
                return String.format(Locale.ROOT, "%.0f", e.getValue().getScore());
            }
        }
        return "-";
    }
}
