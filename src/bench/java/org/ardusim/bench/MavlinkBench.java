package org.ardusim.bench;

import java.util.ArrayList;
import java.util.Collection;
import java.util.Collections;
import java.util.List;
import java.util.Locale;
import org.openjdk.jmh.profile.GCProfiler;
import org.openjdk.jmh.results.BenchmarkResult;
import org.openjdk.jmh.results.IterationResult;
import org.openjdk.jmh.results.Result;
import org.openjdk.jmh.results.RunResult;
import org.openjdk.jmh.runner.Runner;
import org.openjdk.jmh.runner.RunnerException;
import org.openjdk.jmh.runner.options.CommandLineOptionException;
import org.openjdk.jmh.runner.options.CommandLineOptions;
import org.openjdk.jmh.runner.options.Options;
import org.openjdk.jmh.runner.options.OptionsBuilder;
import org.openjdk.jmh.runner.options.TimeValue;

/**
 * Runs {@link MavlinkCodecBenchmark} (JMH, with the GC profiler for bytes allocated per message) and prints, per
 * message and operation, ns/message of ours and of dronefleet, their ratio, and our bytes per message. Extra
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
        Options opts = builder
                .forks(1)
                .warmupIterations(3)
                .warmupTime(TimeValue.milliseconds(500))
                .measurementIterations(7)
                .measurementTime(TimeValue.milliseconds(500))
                .addProfiler(GCProfiler.class)
                .jvmArgsAppend("-Xms256m", "-Xmx256m")
                .parent(cli)
                .build();
        Collection<RunResult> results = new Runner(opts).run();
        System.out.println();
        System.out.print(report(results));
    }

    static String report(Collection<RunResult> results) {
        StringBuilder b = new StringBuilder();
        b.append("MAVLink codec: ns per message, median of the measurement iterations (mean in brackets), "
                + "ours vs dronefleet 1.1.11\n");
        b.append(String.format(Locale.ROOT, "%-20s %-7s %16s %20s %8s %20s %8s %11s%n", "message", "op",
                "ours ns", "dronefleet ns", "ratio", "df packet ns", "ratio", "ours B/msg"));
        List<String> failures = new ArrayList<>();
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
                b.append(String.format(Locale.ROOT, "%-20s %-7s %16s %20s %7.0fx %20s %7.0fx %11s%n", msg,
                        op.toLowerCase(Locale.ROOT), score(ours), score(conn), c / o, score(packet), p / o,
                        alloc(ours)));
                if (!(c / o >= TARGET_RATIO) || !(p / o >= TARGET_RATIO)) {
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
                + "B/msg = JMH gc.alloc.rate.norm)\n");
        b.append(failures.isEmpty()
                ? String.format(Locale.ROOT, "target: ours >= %.0fx faster for encode and decode: MET%n", TARGET_RATIO)
                : String.format(Locale.ROOT, "target: ours >= %.0fx faster: NOT MET for %s%n", TARGET_RATIO, failures));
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
        Result<?> p = r.getPrimaryResult();
        return String.format(Locale.ROOT, "%.1f (%.1f)", median(r), p.getScore());
    }

    private static String alloc(RunResult r) {
        for (var e : r.getSecondaryResults().entrySet()) {
            if (e.getKey().endsWith("gc.alloc.rate.norm")) {
                return String.format(Locale.ROOT, "%.1f", e.getValue().getScore());
            }
        }
        return "-";
    }
}
