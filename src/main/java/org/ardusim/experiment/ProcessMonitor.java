package org.ardusim.experiment;

import java.io.BufferedWriter;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryUsage;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.function.Supplier;
import java.util.regex.Pattern;

/**
 * What the simulator's own process costs over a whole run, from the first UAV started to the last results file
 * written: one sample a period (CPU, resident memory, its high-water mark, heap, threads, open files and
 * sockets; and the same for the processes it started, such as one ArduCopter SITL per UAV) and the CPU time of
 * every thread grouped by the part of the simulator it belongs to. The runner
 * writes {@code resources.csv} (a row a period, one at each state change, one after writing, and a last one in
 * state {@code ENDED} once the run has closed everything) and {@code cpu.csv} when {@code output.resources} is
 * on; both are wall-clock measurements of this machine, so they are not part of a run's reproducible results.
 *
 * <p>Linux reads {@code /proc/self}; elsewhere memory and file columns are NaN / −1 and the CPU split is empty.
 */
public final class ProcessMonitor implements AutoCloseable {
    /** {@code resources.csv}'s header. */
    public static final String RESOURCES_HEADER =
            "wall_s,state,cpu_percent,rss_mb,rss_peak_mb,heap_used_mb,heap_committed_mb,threads,open_files,sockets,"
                    + "children,children_cpu_percent,children_rss_mb";
    /** {@code cpu.csv}'s header. */
    public static final String CPU_HEADER = "part,run_cpu_s,run_percent,test_cpu_s,test_percent";

    /**
     * The parts of the simulator, by the thread names (as the kernel keeps them: 15 characters) that belong to
     * each; the first part whose pattern matches a thread takes it, the last catches the rest.
     */
    public enum Part {
        /** The embedded vehicles' shared physics loop (with the vehicles' own MAVLink encoding). */
        PHYSICS("ardusim-physics.*"),
        /** MAVLink on both ends: the vehicles' socket loop and the Controllers' link loop. */
        MAVLINK("ardusim-vehicle.*|ardusim-link.*|ardusim-sitl.*"),
        /** The simulated radio medium's delivery thread. */
        RADIO_MEDIUM("radio-medium.*"),
        /** Protocol threads, one set per UAV ({@code uav<i>-<name>}), with the radio API calls they make. */
        PROTOCOL("uav\\d+-.*"),
        /** The Swing event thread and the map's sampling. */
        GUI("AWT-.*|ardusim-gui.*|map-tiles.*"),
        /** The runner: supervisor, path recording, collision checks, clock pacing, this monitor. */
        RUNNER("main|ardusim-.*"),
        /** The JVM's garbage collector, and the VM thread, where the serial collector (the launcher's) runs. */
        GC("GC Thread.*|G1 .*|GC .*|VM Periodic.*|VM Thread"),
        /** The JIT compilers. */
        JIT("C1 Compiler.*|C2 Compiler.*"),
        /** Everything else (VM thread, signal dispatcher, pools of libraries). */
        OTHER(".*");

        private final Pattern names;

        Part(String regex) {
            names = Pattern.compile(regex);
        }

        /** The part a thread of this (kernel) name belongs to. */
        public static Part of(String threadName) {
            for (Part p : values()) {
                if (p.names.matcher(threadName).matches()) {
                    return p;
                }
            }
            return OTHER;
        }
    }

    /**
     * One sample; NaN / −1 where the platform does not tell. {@code children}: the live processes this one started
     * (and theirs), {@code childCpuPercent} their CPU since the previous sample, {@code childRssMb} the sum of their
     * resident sets (pages they share, such as one binary's text, counted once per process).
     */
    public record Sample(double wallS, String state, double cpuPercent, double rssMb, double rssPeakMb,
            double heapUsedMb, double heapCommittedMb, int threads, int openFiles, int sockets, int children,
            double childCpuPercent, double childRssMb) {
        Sample withState(String newState) {
            return new Sample(wallS, newState, cpuPercent, rssMb, rssPeakMb, heapUsedMb, heapCommittedMb, threads,
                    openFiles, sockets, children, childCpuPercent, childRssMb);
        }
    }

    private static final Path PROC = Path.of("/proc/self");
    /**
     * Every how many samples the threads' CPU is read too, so that a thread that ends before the test does (a
     * protocol's threads, whose end ends the test) keeps what it used up to the last scan. Not every sample: at
     * 1000 UAVs a scan reads ~3000 pairs of files.
     */
    static final int TASK_SCAN_EVERY = 5;
    private static final long CLOCK_TICKS_PER_S = 100;   // USER_HZ: the unit of /proc/<pid>/task/<tid>/stat times

    private final long periodNanos;
    private final Supplier<String> state;
    private final long startNanos = System.nanoTime();
    private final List<Sample> samples = new ArrayList<>();
    private final CountDownLatch stop = new CountDownLatch(1);
    // CPU seconds by thread id at the marks: a thread that ended keeps the last figure seen of it
    private final Map<Integer, Task> atStart;
    private Map<Integer, Task> testStart;
    private Map<Integer, Task> testEnd;
    /** The latest figure of every thread seen so far (at the marks and every {@link #TASK_SCAN_EVERY}th sample). */
    private final Map<Integer, Task> seen = new java.util.HashMap<>();
    /** {@link #seen} when the test started: the "before" of threads that ended before it. */
    private Map<Integer, Task> seenAtTestStart = Map.of();
    private long sampleCount;
    private long lastCpuNanos = processCpuNanos();
    private long lastSampleNanos = startNanos;
    /** The CPU seconds of every descendant process at the previous sample, by pid. */
    private Map<Long, Double> lastChildCpu = new java.util.HashMap<>();
    private Thread thread;

    /** A monitor sampling every {@code periodMillis}; {@code state} names the experiment's state per sample. */
    public ProcessMonitor(long periodMillis, Supplier<String> state) {
        if (periodMillis <= 0) {
            throw new IllegalArgumentException("period must be > 0 ms, got " + periodMillis);
        }
        this.periodNanos = TimeUnit.MILLISECONDS.toNanos(periodMillis);
        this.state = state;
        this.atStart = cpuByTask();
        seen.putAll(atStart);
    }

    /** Starts the sampling thread ({@code ardusim-resources}); the first sample is taken at once. */
    public synchronized ProcessMonitor start() {
        if (thread == null) {
            thread = new Thread(this::loop, "ardusim-resources");
            thread.setDaemon(true);
            thread.start();
        }
        return this;
    }

    private void loop() {
        try {
            do {
                sample();
            } while (!stop.await(periodNanos, TimeUnit.NANOSECONDS));
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** Takes one sample now (the thread does this each period; the runner once more at the very end). */
    public synchronized Sample sample() {
        long now = System.nanoTime();
        long cpu = processCpuNanos();
        double pct = Double.NaN;
        if (cpu >= 0 && lastCpuNanos >= 0 && now > lastSampleNanos) {
            pct = 100.0 * (cpu - lastCpuNanos) / (now - lastSampleNanos);
        }
        lastCpuNanos = cpu;
        double intervalS = (now - lastSampleNanos) / 1e9;
        lastSampleNanos = now;
        double[] children = children(intervalS);
        MemoryUsage heap = ManagementFactory.getMemoryMXBean().getHeapMemoryUsage();
        int[] files = openFiles();
        Sample s = new Sample((now - startNanos) / 1e9, state.get(), pct, statusMb("VmRSS"), statusMb("VmHWM"),
                heap.getUsed() / 1048576.0, heap.getCommitted() / 1048576.0,
                ManagementFactory.getThreadMXBean().getThreadCount(), files[0], files[1], (int) children[0],
                children[1], children[2]);
        samples.add(s);
        if (++sampleCount % TASK_SCAN_EVERY == 0) {
            seen.putAll(cpuByTask());
        }
        return s;
    }

    /** Marks the start of the test: {@code cpu.csv}'s test columns count from here. */
    public synchronized void testStarted() {
        testStart = cpuByTask();
        seen.putAll(testStart);
        seenAtTestStart = new java.util.HashMap<>(seen);
    }

    /** Marks the end of the test. */
    public synchronized void testEnded() {
        if (testStart != null && testEnd == null) {
            seen.putAll(cpuByTask());
            testEnd = new java.util.HashMap<>(seen);   // with the threads that ended during the test
        }
    }

    /** Every sample so far. */
    public synchronized List<Sample> samples() {
        return List.copyOf(samples);
    }

    /** The process's resident-set high-water mark so far, MB (NaN where unknown): the whole run's peak. */
    public static double peakRssMb() {
        return statusMb("VmHWM");
    }

    /**
     * CPU seconds per part since this monitor was made ({@code run}) and between {@link #testStarted()} and
     * {@link #testEnded()} ({@code test}; to now when the test has not ended).
     */
    public synchronized Map<Part, double[]> cpuSplit() {
        Map<Integer, Task> latest = new java.util.HashMap<>(seen);
        latest.putAll(cpuByTask());
        Map<Part, double[]> out = new LinkedHashMap<>();
        for (Part p : Part.values()) {
            out.put(p, new double[2]);
        }
        latest.forEach((tid, t) -> {
            Task before = atStart.get(tid);
            out.get(t.part())[0] += Math.max(0, t.cpuS() - (before == null ? 0 : before.cpuS()));
        });
        if (testStart != null) {
            Map<Integer, Task> end = testEnd != null ? testEnd : cpuByTask();
            end.forEach((tid, t) -> {
                Task before = testStart.containsKey(tid) ? testStart.get(tid) : seenAtTestStart.get(tid);
                out.get(t.part())[1] += Math.max(0, t.cpuS() - (before == null ? 0 : before.cpuS()));
            });
        }
        return out;
    }

    /** Writes {@code resources.csv} (every sample, one more taken now) and {@code cpu.csv} into {@code folder}. */
    public void write(Path folder) throws IOException {
        stopSampling();
        sample();
        try (BufferedWriter w = Files.newBufferedWriter(folder.resolve("resources.csv"), StandardCharsets.UTF_8)) {
            w.write(RESOURCES_HEADER);
            w.write('\n');
            for (Sample s : samples()) {
                w.write(row(s));
            }
        }
        Map<Part, double[]> split = cpuSplit();
        double runTotal = split.values().stream().mapToDouble(v -> v[0]).sum();
        double testTotal = split.values().stream().mapToDouble(v -> v[1]).sum();
        try (BufferedWriter w = Files.newBufferedWriter(folder.resolve("cpu.csv"), StandardCharsets.UTF_8)) {
            w.write(CPU_HEADER);
            w.write('\n');
            for (var e : split.entrySet()) {
                double[] v = e.getValue();
                w.write(String.format(Locale.ROOT, "%s,%.2f,%.1f,%.2f,%.1f%n",
                        e.getKey().name().toLowerCase(Locale.ROOT), v[0], runTotal > 0 ? 100 * v[0] / runTotal : 0,
                        v[1], testTotal > 0 ? 100 * v[1] / testTotal : 0));
            }
        }
    }

    /**
     * Appends one more row, taken now in state {@code state}, to the {@code resources.csv} of a finished folder:
     * the runner's last word, after it closed everything the run opened. Quietly nothing when the file is gone.
     */
    public void appendFinal(Path folder, String state) {
        Path f = folder.resolve("resources.csv");
        if (!Files.isRegularFile(f)) {
            return;
        }
        Sample s = sample();
        try {
            Files.writeString(f, row(s.withState(state)), StandardCharsets.UTF_8,
                    java.nio.file.StandardOpenOption.APPEND);
        } catch (IOException e) {
            // the folder is finished; a missing last row is not worth failing the run
        }
    }

    private static String row(Sample s) {
        return String.format(Locale.ROOT, "%.2f,%s,%.1f,%.1f,%.1f,%.1f,%.1f,%d,%d,%d,%d,%.1f,%.1f%n", s.wallS(),
                s.state(), s.cpuPercent(), s.rssMb(), s.rssPeakMb(), s.heapUsedMb(), s.heapCommittedMb(),
                s.threads(), s.openFiles(), s.sockets(), s.children(), s.childCpuPercent(), s.childRssMb());
    }

    /** One line for run.log: peak RSS, mean CPU and the largest parts of the test's CPU. */
    public synchronized String text() {
        double sum = 0;
        int n = 0;
        for (Sample s : samples) {
            if (Double.isFinite(s.cpuPercent())) {
                sum += s.cpuPercent();
                n++;
            }
        }
        StringBuilder b = new StringBuilder(String.format(Locale.ROOT,
                "process: RSS peak %.0f MB, CPU mean %.0f %% (100 %% = one core), %d samples", peakRssMb(),
                n == 0 ? Double.NaN : sum / n, samples.size()));
        Map<Part, double[]> split = cpuSplit();
        double total = split.values().stream().mapToDouble(v -> v[1]).sum();
        if (total > 0) {
            b.append("; test CPU");
            split.entrySet().stream().sorted((x, y) -> Double.compare(y.getValue()[1], x.getValue()[1])).limit(4)
                    .forEach(e -> b.append(String.format(Locale.ROOT, " %s %.0f %%",
                            e.getKey().name().toLowerCase(Locale.ROOT), 100 * e.getValue()[1] / total)));
        }
        return b.toString();
    }

    private void stopSampling() {
        stop.countDown();
        Thread t;
        synchronized (this) {
            t = thread;
        }
        if (t != null && t != Thread.currentThread()) {
            try {
                t.join(TimeUnit.NANOSECONDS.toMillis(periodNanos) + 5000);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
    }

    @Override
    public void close() {
        stopSampling();
    }

    /** One thread's part and CPU seconds (user + system). */
    record Task(Part part, double cpuS) {
    }

    /** Every live thread of this process by thread id. */
    static Map<Integer, Task> cpuByTask() {
        Map<Integer, Task> out = new java.util.HashMap<>();
        Path tasks = PROC.resolve("task");
        if (!Files.isDirectory(tasks)) {
            return out;
        }
        try (DirectoryStream<Path> ds = Files.newDirectoryStream(tasks)) {
            for (Path task : ds) {
                String stat;
                try {
                    stat = Files.readString(task.resolve("stat"), StandardCharsets.ISO_8859_1);
                } catch (IOException e) {
                    continue;   // the thread ended between the listing and the read
                }
                int open = stat.indexOf('(');
                int close = stat.lastIndexOf(')');
                if (open < 0 || close < open) {
                    continue;
                }
                String name = stat.substring(open + 1, close);
                double s = statCpuSeconds(stat);
                double exact = schedstatSeconds(task);   // nanoseconds where the kernel has it; ticks are 10 ms
                if (exact >= 0) {
                    s = exact;
                }
                out.put(Integer.parseInt(task.getFileName().toString()), new Task(Part.of(name), s));
            }
        } catch (IOException | RuntimeException e) {
            return out;
        }
        return out;
    }

    /** The thread's time on the CPU from {@code schedstat} (its first field, ns), or −1 where there is none. */
    private static double schedstatSeconds(Path task) {
        try {
            String line = Files.readString(task.resolve("schedstat"), StandardCharsets.ISO_8859_1);
            int sp = line.indexOf(' ');
            return Long.parseLong(sp < 0 ? line.strip() : line.substring(0, sp)) / 1e9;
        } catch (IOException | RuntimeException e) {
            return -1;
        }
    }

    /**
     * {live descendant processes, their CPU % over the last {@code intervalS}, the sum of their RSS in MB}; a
     * process that started in the interval counts all its CPU in it, one that ended loses its last interval's.
     * {0, NaN, NaN} where there is no /proc.
     */
    private double[] children(double intervalS) {
        if (!Files.isDirectory(PROC)) {
            return new double[] {0, Double.NaN, Double.NaN};
        }
        Map<Long, Double> cpu = new java.util.HashMap<>();
        double used = 0;
        double rss = 0;
        for (ProcessHandle h : (Iterable<ProcessHandle>) ProcessHandle.current().descendants()::iterator) {
            Path proc = Path.of("/proc", Long.toString(h.pid()));
            double s = processCpuSeconds(proc);
            double mb = statusMb(proc, "VmRSS");
            if (s < 0 || Double.isNaN(mb)) {
                continue;   // ended between the listing and the read
            }
            cpu.put(h.pid(), s);
            used += Math.max(0, s - lastChildCpu.getOrDefault(h.pid(), 0.0));
            rss += mb;
        }
        lastChildCpu = cpu;
        return new double[] {cpu.size(), intervalS > 0 ? 100 * used / intervalS : Double.NaN, rss};
    }

    /** A process's CPU seconds (user + system) from its {@code stat}, or −1 when it is gone. */
    private static double processCpuSeconds(Path proc) {
        try {
            return statCpuSeconds(Files.readString(proc.resolve("stat"), StandardCharsets.ISO_8859_1));
        } catch (IOException | RuntimeException e) {
            return -1;
        }
    }

    /** User + system seconds from the text of a process's or thread's {@code stat} (10 ms ticks). */
    private static double statCpuSeconds(String stat) {
        String[] f = stat.substring(stat.lastIndexOf(')') + 2).split(" ");
        // after the name: state(0) ppid pgrp session tty tpgid flags minflt cminflt majflt cmajflt utime(11) stime
        return (Long.parseLong(f[11]) + Long.parseLong(f[12])) / (double) CLOCK_TICKS_PER_S;
    }

    private static double statusMb(String key) {
        return statusMb(PROC, key);
    }

    private static double statusMb(Path proc, String key) {
        try {
            for (String line : Files.readAllLines(proc.resolve("status"), StandardCharsets.ISO_8859_1)) {
                if (line.startsWith(key + ":")) {
                    String[] f = line.substring(key.length() + 1).trim().split("\\s+");
                    return Long.parseLong(f[0]) / 1024.0;   // kB
                }
            }
        } catch (IOException | RuntimeException e) {
            return Double.NaN;
        }
        return Double.NaN;
    }

    /**
     * {open files, of which network sockets}; −1 each where there is no /proc. Unix-domain sockets are not counted:
     * the runs open none, and the JDK keeps one of its own for the process's life (from Java 17's start, or from the
     * first socket channel on Java 25), which would read as a socket a run left open.
     */
    private static int[] openFiles() {
        Path fd = PROC.resolve("fd");
        if (!Files.isDirectory(fd)) {
            return new int[] {-1, -1};
        }
        int files = 0;
        Set<String> sockets = new HashSet<>();
        try (DirectoryStream<Path> ds = Files.newDirectoryStream(fd)) {
            for (Path p : ds) {
                files++;
                try {
                    String target = Files.readSymbolicLink(p).toString();
                    if (target.startsWith("socket:[")) {
                        sockets.add(target.substring("socket:[".length(), target.length() - 1));
                    }
                } catch (IOException e) {
                    // closed between the listing and the read
                }
            }
        } catch (IOException e) {
            return new int[] {-1, -1};
        }
        if (!sockets.isEmpty()) {
            sockets.removeAll(unixSocketInodes());
        }
        return new int[] {files, sockets.size()};
    }

    /** The inodes of the unix-domain sockets in /proc/self/net/unix (its 7th column); none when unreadable. */
    private static Set<String> unixSocketInodes() {
        Set<String> inodes = new HashSet<>();
        try (var lines = Files.lines(PROC.resolve("net/unix"))) {
            lines.skip(1).forEach(l -> {
                String[] f = l.trim().split("\\s+");
                if (f.length > 6) {
                    inodes.add(f[6]);
                }
            });
        } catch (IOException | UncheckedIOException e) {
            return Set.of();
        }
        return inodes;
    }

    private static long processCpuNanos() {
        if (ManagementFactory.getOperatingSystemMXBean() instanceof com.sun.management.OperatingSystemMXBean os) {
            return os.getProcessCpuTime();
        }
        return -1;
    }
}
