package org.ardusim.bench;

import io.dronefleet.mavlink.MavlinkConnection;
import io.dronefleet.mavlink.common.CommonDialect;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.lang.management.ManagementFactory;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.ardusim.mavlink.MavlinkEncoder;
import org.ardusim.mavlink.MavlinkFrame;
import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MavlinkParser;
import org.ardusim.mavlink.messages.CommandLong;
import org.ardusim.mavlink.messages.GlobalPositionInt;

/**
 * The same encode and decode operations as {@link MavlinkCodecBenchmark}, timed in this thread's CPU time
 * (ThreadMXBean) rather than wall time, in rounds that interleave ours and dronefleet: on a shared machine the
 * time other processes take from this thread is not counted, and both libraries meet the same conditions. Bytes
 * allocated per message come from ThreadMXBean too. Reported: the median round of each operation.
 */
final class MavlinkCpuTimeBench {
    private static final int WARMUP_ROUNDS = 10;
    private static final int ROUNDS = 21;
    private static final long ROUND_CPU_NANOS = 20_000_000L;

    private final com.sun.management.ThreadMXBean threads =
            (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
    long sink;
    Object last;

    /** One operation, repeated {@code n} times. */
    interface Op {
        void run(int n) throws IOException;
    }

    record Case(String message, String op, String library, Op body, long[] ops, double[] nsPerOp,
                double[] bytesPerOp) {
    }

    List<Case> cases() {
        List<Case> out = new ArrayList<>();
        for (String name : new String[] {"GLOBAL_POSITION_INT", "COMMAND_LONG"}) {
            MavlinkMessage ours = MavlinkCodecBenchmark.sample(name);
            Object theirs = MavlinkCodecBenchmark.dronefleetOf(ours);
            byte[] frame = MavlinkEncoder.toBytes(ours, 0, 1, 1);
            MavlinkEncoder encoder = new MavlinkEncoder(1, 1);
            byte[] buf = new byte[MavlinkFrame.MAX_FRAME_LENGTH];
            MavlinkParser parser = new MavlinkParser(f -> {
                // kept, as a consumer would keep it: the record escapes (and costs its allocation)
                if (f.msgId() == GlobalPositionInt.ID) {
                    last = GlobalPositionInt.decode(f.reader());
                } else if (f.msgId() == CommandLong.ID) {
                    last = CommandLong.decode(f.reader());
                }
            });
            MavlinkConnection sending = MavlinkConnection.builder(InputStream.nullInputStream(),
                    new MavlinkCodecBenchmark.DiscardingOutputStream()).defaultDialect(new CommonDialect()).build();
            MavlinkConnection receiving = MavlinkConnection.builder(
                    new MavlinkCodecBenchmark.RepeatingInputStream(frame), OutputStream.nullOutputStream())
                    .defaultDialect(new CommonDialect()).build();
            out.add(newCase(name, "encode", "ours", n -> {
                for (int i = 0; i < n; i++) {
                    sink += encoder.encode(ours, false, buf, 0);
                }
            }));
            out.add(newCase(name, "encode", "dronefleet", n -> {
                for (int i = 0; i < n; i++) {
                    sending.send2(1, 1, theirs);
                }
            }));
            out.add(newCase(name, "decode", "ours", n -> {
                for (int i = 0; i < n; i++) {
                    parser.feed(frame, 0, frame.length);
                }
            }));
            out.add(newCase(name, "decode", "dronefleet", n -> {
                for (int i = 0; i < n; i++) {
                    last = receiving.next().getPayload();
                }
            }));
        }
        return out;
    }

    private static Case newCase(String message, String op, String library, Op body) {
        return new Case(message, op, library, body, new long[] {1000}, new double[ROUNDS], new double[ROUNDS]);
    }

    /** Runs every case round after round and returns the report. */
    String run() {
        List<Case> cases = cases();
        for (int round = -WARMUP_ROUNDS; round < ROUNDS; round++) {
            for (Case c : cases) {
                long n = c.ops()[0];
                long a0 = threads.getCurrentThreadAllocatedBytes();
                long t0 = threads.getCurrentThreadCpuTime();
                try {
                    c.body().run((int) n);
                } catch (IOException e) {
                    throw new UncheckedIOException(e);
                }
                long t1 = threads.getCurrentThreadCpuTime();
                long a1 = threads.getCurrentThreadAllocatedBytes();
                long cpu = Math.max(1, t1 - t0);
                if (round >= 0) {
                    c.nsPerOp()[round] = cpu / (double) n;
                    c.bytesPerOp()[round] = (a1 - a0) / (double) n;
                }
                // size the next batch to about ROUND_CPU_NANOS of CPU time
                c.ops()[0] = Math.max(100, Math.min(50_000_000, n * ROUND_CPU_NANOS / cpu));
            }
        }
        StringBuilder b = new StringBuilder();
        b.append(String.format(Locale.ROOT, "CPU time per message (thread CPU time, median of %d interleaved rounds "
                + "of ~%d ms each):%n", ROUNDS, ROUND_CPU_NANOS / 1_000_000));
        b.append(String.format(Locale.ROOT, "%-20s %-7s %12s %16s %8s %11s %10s%n", "message", "op", "ours ns",
                "dronefleet ns", "ratio", "ours B/msg", "df B/msg"));
        for (int i = 0; i < cases.size(); i += 2) {
            Case o = cases.get(i);
            Case d = cases.get(i + 1);
            double on = median(o.nsPerOp());
            double dn = median(d.nsPerOp());
            b.append(String.format(Locale.ROOT, "%-20s %-7s %12.1f %16.1f %7.0fx %11.1f %10.0f%n", o.message(),
                    o.op(), on, dn, dn / on, median(o.bytesPerOp()), median(d.bytesPerOp())));
        }
        b.append(sink == Long.MIN_VALUE && last == null ? "\n" : "");
        return b.toString();
    }

    static double median(double[] v) {
        double[] s = v.clone();
        Arrays.sort(s);
        int n = s.length;
        return n % 2 == 1 ? s[n / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
    }
}
