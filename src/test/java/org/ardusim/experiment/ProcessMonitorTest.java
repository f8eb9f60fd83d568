package org.ardusim.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import org.ardusim.experiment.ProcessMonitor.Part;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/** The CPU split by part: real threads burning real CPU, read back from /proc (Linux only). */
class ProcessMonitorTest {

    @Test
    @Timeout(value = 60, unit = TimeUnit.SECONDS)
    void aProtocolThreadThatEndsBeforeTheTestKeepsTheCpuItUsedInTheTestColumn() throws Exception {
        assumeTrue(Files.isDirectory(Path.of("/proc/self/task")), "needs /proc (Linux)");
        try (ProcessMonitor m = new ProcessMonitor(10, () -> "TEST_IN_PROGRESS")) {
            m.start();
            m.testStarted();
            int before = m.samples().size();
            AtomicLong burnedNanos = new AtomicLong();
            Thread t = new Thread(() -> {
                var mx = ManagementFactory.getThreadMXBean();
                long start = mx.getCurrentThreadCpuTime();
                double x = 0;
                while (mx.getCurrentThreadCpuTime() - start < 300_000_000L) {
                    for (int i = 0; i < 100_000; i++) {
                        x += Math.sqrt(i + x);
                    }
                }
                burnedNanos.set(mx.getCurrentThreadCpuTime() - start + (x < 0 ? 1 : 0));
                // alive through at least two task scans after the work: the monitor has seen what it used
                int need = m.samples().size() + 2 * ProcessMonitor.TASK_SCAN_EVERY;
                while (m.samples().size() < need) {
                    try {
                        Thread.sleep(1);
                    } catch (InterruptedException e) {
                        return;
                    }
                }
            }, "uav7-burner");
            t.start();
            t.join();
            assertThat(m.samples().size()).isGreaterThan(before);
            m.testEnded();   // the thread is gone: only the scans saw it
            double testCpu = m.cpuSplit().get(Part.PROTOCOL)[1];
            assertThat(burnedNanos.get()).isGreaterThanOrEqualTo(300_000_000L);
            assertThat(testCpu).as("protocol CPU s in the test (the thread burned %.3f s)", burnedNanos.get() / 1e9)
                    .isGreaterThanOrEqualTo(0.29).isLessThan(burnedNanos.get() / 1e9 + 0.1);
        }
    }
}
