package org.ardusim.time;

import java.io.IOException;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.concurrent.TimeUnit;

/**
 * Virtual time's threads on one CPU of their own (Linux). In virtual time one experiment thread runs at a time and
 * the turn passes from one to the next thousands of times per simulated second ({@link VirtualClock}); each pass is
 * an unpark of the next thread and a park of the current one. Left to the OS, the woken thread goes to whichever
 * CPU is idle — in virtual time the other one, nearly always — and on a virtual machine waking an idle virtual CPU
 * is a trip through the host: 35 µs a hand-over between two threads on the 2-core KVM guest of docs/benchmarks.md,
 * 3.6 µs with both threads on one CPU. And a woken thread preempts its waker, which then has to be scheduled once
 * more just to park: two context switches a hand-over instead of one.
 *
 * <p>So the thread about to create an experiment's threads (the runner, before its clock's first participant
 * starts) calls {@link #apply()}: it moves to one CPU and to {@code SCHED_BATCH} (a woken batch thread does not
 * preempt its waker), and every thread it starts from then on inherits both (Linux copies a thread's affinity and
 * policy to the threads it creates). The JVM's own threads — the JIT compilers, the garbage collector — keep every
 * CPU. {@link #close()} gives the thread back the CPUs and the policy it had; threads already started keep theirs
 * until they end.
 *
 * <p>The CPU is claimed, highest-numbered first among the CPUs the thread may use, in this process and, through a
 * lock file per CPU in {@code java.io.tmpdir/ardusim-cpus}, against every other ArduSim process on the machine
 * (batch jobs in one JVM, shards started side by side by GNU parallel): two runs never share a CPU while another is
 * free. When every CPU is claimed, or the thread may use one CPU only, it is not pinned (still {@code SCHED_BATCH}).
 * The work is done by util-linux's {@code taskset} and {@code chrt}; off Linux or without them nothing changes, and
 * {@link #description()} says why. None of this changes what a run computes, only how fast: virtual time's order
 * does not depend on the machine.
 */
public final class CpuPinning implements AutoCloseable {

    /** CPUs claimed by this process's runs now; guarded by itself. */
    private static final Set<Integer> CLAIMED = new HashSet<>();
    private static final long COMMAND_TIMEOUT_S = 10;

    private final String tid;
    /** The CPUs the thread had (kernel list), given back by {@link #close()}. */
    private final String originalCpus;
    /** The CPU the thread was pinned to, null when it was not. */
    private final Claim claim;
    private final boolean batch;
    private final String description;
    private boolean closed;

    private CpuPinning(String tid, String originalCpus, Claim claim, boolean batch, String description) {
        this.tid = tid;
        this.originalCpus = originalCpus;
        this.claim = claim;
        this.batch = batch;
        this.description = description;
    }

    private static CpuPinning none(String why) {
        return new CpuPinning(null, null, null, false, why);
    }

    /**
     * Pins the calling thread (and so the threads it starts from now on) to a CPU claimed for it, as
     * {@code SCHED_BATCH}, as far as this machine allows. Never throws: what could not be done is in
     * {@link #description()}.
     */
    public static CpuPinning apply() {
        return apply(Path.of(System.getProperty("java.io.tmpdir"), "ardusim-cpus"));
    }

    /** {@link #apply()} with the claims' lock files in {@code lockDir} (tests). */
    static CpuPinning apply(Path lockDir) {
        if (!System.getProperty("os.name", "").toLowerCase(Locale.ROOT).contains("linux")) {
            return none("threads left to the OS (pinning needs Linux)");
        }
        String tid;
        List<Integer> allowed;
        String allowedText;
        int policy;
        try {
            Path self = Path.of("/proc/thread-self");
            tid = Files.readSymbolicLink(self).getFileName().toString();
            allowedText = field(Files.readString(self.resolve("status"), StandardCharsets.US_ASCII),
                    "Cpus_allowed_list:");
            allowed = parseCpuList(allowedText);
            policy = policyOf(Files.readString(self.resolve("stat"), StandardCharsets.US_ASCII));
        } catch (IOException | RuntimeException e) {
            return none("threads left to the OS (cannot read /proc/thread-self: " + e.getMessage() + ")");
        }
        Claim claim = null;
        String where;
        if (allowed.size() < 2) {
            where = "threads on the one CPU this process may use";
        } else {
            for (int i = allowed.size() - 1; i >= 0 && claim == null; i--) {
                claim = Claim.of(lockDir, allowed.get(i));
            }
            if (claim == null) {
                where = "threads not pinned: every CPU of " + allowedText + " is claimed by another run";
            } else {
                String failed = run("taskset", "-p", "-c", Integer.toString(claim.cpu), tid);
                if (failed != null) {
                    claim.release();
                    return none("threads left to the OS (" + failed + ")");
                }
                where = "threads on CPU " + claim.cpu + " of " + allowedText;
            }
        }
        boolean batch = false;
        if (policy == 0) {   // SCHED_OTHER; a thread already on another policy keeps it
            String failed = run("chrt", "-b", "-p", "0", tid);
            batch = failed == null;
            where += batch ? ", SCHED_BATCH" : " (" + failed + ")";
        }
        return new CpuPinning(tid, allowedText, claim, batch, where);
    }

    /** What was done, for the console: "threads on CPU 1 of 0-1, SCHED_BATCH", or why not. */
    public String description() {
        return description;
    }

    /** The CPU claimed, or -1 when the thread was not pinned. */
    public int cpu() {
        return claim == null ? -1 : claim.cpu;
    }

    /** Gives the thread back its CPUs and policy and releases the claim; idempotent, never throws. */
    @Override
    public void close() {
        synchronized (this) {
            if (closed) {
                return;
            }
            closed = true;
        }
        if (batch) {
            run("chrt", "-o", "-p", "0", tid);
        }
        if (claim != null) {
            run("taskset", "-p", "-c", originalCpus, tid);
            claim.release();
        }
    }

    @Override
    public String toString() {
        return "CpuPinning(" + description + ")";
    }

    // ------------------------------------------------------------------ claims

    /** A CPU claimed in this process and, through its lock file, against other processes (null lock: none). */
    private record Claim(int cpu, FileChannel channel, FileLock lock) {

        /** Claims {@code cpu}; null when it is taken. */
        static Claim of(Path dir, int cpu) {
            synchronized (CLAIMED) {
                if (!CLAIMED.add(cpu)) {
                    return null;
                }
            }
            FileChannel channel = null;
            try {
                Files.createDirectories(dir);
                channel = FileChannel.open(dir.resolve("cpu-" + cpu + ".lock"), StandardOpenOption.CREATE,
                        StandardOpenOption.WRITE);
                FileLock lock = channel.tryLock();
                if (lock != null) {
                    return new Claim(cpu, channel, lock);
                }
            } catch (IOException | OverlappingFileLockException e) {
                // no lock directory (another user's, a read-only tmp): claims then hold in this process only
                if (channel == null) {
                    return new Claim(cpu, null, null);
                }
            }
            new Claim(cpu, channel, null).release();   // another process holds it
            return null;
        }

        void release() {
            try {
                if (lock != null) {
                    lock.release();
                }
            } catch (IOException e) {
                // closing the channel below releases it too
            }
            if (channel != null) {
                try {
                    channel.close();
                } catch (IOException e) {
                    // nothing left to release
                }
            }
            synchronized (CLAIMED) {
                CLAIMED.remove(cpu);
            }
        }
    }

    // ------------------------------------------------------------------ the OS

    /** Runs a command; null when it exits with 0, else a short reason. Keeps the caller's interrupt. */
    private static String run(String... command) {
        Process p;
        try {
            p = new ProcessBuilder(command).redirectErrorStream(true).start();
        } catch (IOException e) {
            return command[0] + " not available";
        }
        boolean interrupted = false;
        try {
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(COMMAND_TIMEOUT_S);
            while (true) {
                try {
                    if (!p.waitFor(Math.max(0, deadline - System.nanoTime()), TimeUnit.NANOSECONDS)) {
                        p.destroyForcibly();
                        return command[0] + " did not answer in " + COMMAND_TIMEOUT_S + " s";
                    }
                    break;
                } catch (InterruptedException e) {
                    interrupted = true;
                }
            }
            if (p.exitValue() == 0) {
                return null;
            }
            String out;
            try {
                out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8).strip();
            } catch (IOException e) {
                out = "";
            }
            int nl = out.indexOf('\n');
            return command[0] + " failed: " + (nl < 0 ? out : out.substring(0, nl));
        } finally {
            if (interrupted) {
                Thread.currentThread().interrupt();
            }
        }
    }

    /** The value after {@code key} on its line of a /proc status file. */
    static String field(String status, String key) {
        for (String line : status.split("\n")) {
            if (line.startsWith(key)) {
                return line.substring(key.length()).strip();
            }
        }
        throw new IllegalArgumentException("no " + key);
    }

    /** A kernel CPU list ("0-3,8,10-11") as sorted CPU numbers. */
    static List<Integer> parseCpuList(String list) {
        List<Integer> cpus = new ArrayList<>();
        for (String part : list.strip().split(",")) {
            if (part.isEmpty()) {
                continue;
            }
            int dash = part.indexOf('-');
            int from = Integer.parseInt(dash < 0 ? part : part.substring(0, dash));
            int to = dash < 0 ? from : Integer.parseInt(part.substring(dash + 1));
            for (int c = from; c <= to; c++) {
                cpus.add(c);
            }
        }
        cpus.sort(null);
        return cpus;
    }

    /** The scheduling policy (field 41) of a /proc stat line; the name field may hold spaces and parentheses. */
    static int policyOf(String stat) {
        String[] after = stat.substring(stat.lastIndexOf(')') + 2).strip().split(" ");
        return Integer.parseInt(after[41 - 3]);
    }
}
