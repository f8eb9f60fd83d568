package org.ardusim.protocol.loadtest;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.lang.management.OperatingSystemMXBean;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CopyOnWriteArrayList;

/**
 * The process's CPU use and memory, one sample a call: CPU % since the previous sample (100 % = one core busy,
 * so up to 100 × cores), resident set size from {@code /proc/self/status} (NaN where there is none) and the used
 * Java heap. {@code resources.csv}: {@code wall_s,cpu_percent,rss_mb,heap_mb,threads}.
 */
final class ResourceSampler {
    record Sample(double wallS, double cpuPercent, double rssMb, double heapMb, int threads) {
    }

    private final List<Sample> samples = new CopyOnWriteArrayList<>();
    private long lastCpuNanos = -1;
    private double lastWallS;

    /** Takes one sample at {@code wallS} seconds (wall time since the test started). */
    void sample(double wallS) {
        long cpu = processCpuNanos();
        double pct = Double.NaN;
        if (lastCpuNanos >= 0 && cpu >= 0 && wallS > lastWallS) {
            pct = 100.0 * (cpu - lastCpuNanos) / 1e9 / (wallS - lastWallS);
        }
        lastCpuNanos = cpu;
        lastWallS = wallS;
        Runtime rt = Runtime.getRuntime();
        samples.add(new Sample(wallS, pct, rssMb(), (rt.totalMemory() - rt.freeMemory()) / 1048576.0,
                Thread.activeCount()));
    }

    List<Sample> samples() {
        return List.copyOf(samples);
    }

    void write(Path file) throws IOException {
        StringBuilder b = new StringBuilder("wall_s,cpu_percent,rss_mb,heap_mb,threads\n");
        for (Sample s : samples) {
            b.append(String.format(Locale.ROOT, "%.2f,%.1f,%.1f,%.1f,%d%n", s.wallS(), s.cpuPercent(), s.rssMb(),
                    s.heapMb(), s.threads()));
        }
        Files.writeString(file, b);
    }

    String text() {
        double maxCpu = 0;
        double sumCpu = 0;
        int n = 0;
        double maxRss = Double.NaN;
        for (Sample s : samples) {
            if (!Double.isNaN(s.cpuPercent())) {
                maxCpu = Math.max(maxCpu, s.cpuPercent());
                sumCpu += s.cpuPercent();
                n++;
            }
            if (!Double.isNaN(s.rssMb())) {
                maxRss = Double.isNaN(maxRss) ? s.rssMb() : Math.max(maxRss, s.rssMb());
            }
        }
        return String.format(Locale.ROOT, "process: %d samples, CPU mean %.0f %%, max %.0f %%; RSS max %.0f MB",
                samples.size(), n == 0 ? Double.NaN : sumCpu / n, maxCpu, maxRss);
    }

    private static long processCpuNanos() {
        OperatingSystemMXBean os = ManagementFactory.getOperatingSystemMXBean();
        if (os instanceof com.sun.management.OperatingSystemMXBean sun) {
            return sun.getProcessCpuTime();
        }
        return -1;
    }

    private static double rssMb() {
        try {
            for (String l : Files.readAllLines(Path.of("/proc/self/status"))) {
                if (l.startsWith("VmRSS:")) {
                    String[] f = l.trim().split("\\s+");
                    return Long.parseLong(f[1]) / 1024.0;   // kB
                }
            }
        } catch (IOException | RuntimeException e) {
            return Double.NaN;
        }
        return Double.NaN;
    }
}
