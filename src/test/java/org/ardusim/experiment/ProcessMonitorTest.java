package org.ardusim.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.net.StandardProtocolFamily;
import java.net.UnixDomainSocketAddress;
import java.nio.channels.ServerSocketChannel;
import java.nio.channels.SocketChannel;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.Predicate;
import org.ardusim.experiment.ProcessMonitor.Part;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * The CPU split by part and the processes a run starts: real threads and a real child process burning real CPU,
 * read back from /proc (Linux only).
 */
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

    @Test
    @Timeout(value = 60, unit = TimeUnit.SECONDS)
    void aChildProcessCountsInTheChildrenColumnsWhileItLivesAndNotAfter() throws Exception {
        assumeTrue(Files.isDirectory(Path.of("/proc/self/task")), "needs /proc (Linux)");
        // 64 MB written (so resident) and then a busy loop: what one SITL process looks like to the monitor
        Process child = new ProcessBuilder("python3", "-c", "b = bytearray(64 << 20)\nwhile True: b[0] ^= 1")
                .redirectErrorStream(true).redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
        try (ProcessMonitor m = new ProcessMonitor(50, () -> "TEST_IN_PROGRESS")) {
            m.start();
            ProcessMonitor.Sample busy = awaitSample(m, s -> s.children() == 1 && s.childRssMb() >= 64
                    && s.childCpuPercent() > 0);
            assertThat(busy.childRssMb()).as("the child's own memory, not this JVM's").isLessThan(64 + 100);
            child.destroyForcibly();
            child.waitFor();
            ProcessMonitor.Sample after = awaitSample(m, s -> s.children() == 0);
            assertThat(after.childRssMb()).isZero();
            assertThat(after.childCpuPercent()).isZero();
        } finally {
            child.destroyForcibly();
        }
    }

    @Test
    @Timeout(value = 60, unit = TimeUnit.SECONDS)
    void theSocketsColumnCountsNetworkSocketsAndNotTheJdksUnixSocket() throws Exception {
        assumeTrue(Files.isDirectory(Path.of("/proc/self/net")), "needs /proc (Linux)");
        List<String> seen = new ArrayList<>();
        try (ProcessMonitor m = new ProcessMonitor(1000, () -> "TEST_IN_PROGRESS");
                ServerSocketChannel first = ServerSocketChannel.open()) {
            // a socket channel opened, so the JDK's own unix-domain socket exists whatever the Java
            first.bind(new InetSocketAddress("127.0.0.1", 0));
            // other tests' threads of this JVM may open or close a socket between two samples: a few tries
            for (int attempt = 0; attempt < 5; attempt++) {
                int before = m.sample().sockets();
                int during;
                try (ServerSocket s = new ServerSocket(0, 1, InetAddress.getLoopbackAddress());
                        SocketChannel c = SocketChannel.open(s.getLocalSocketAddress());
                        Socket accepted = s.accept();
                        UnixPair unix = new UnixPair()) {
                    during = m.sample().sockets();
                }
                int after = m.sample().sockets();
                seen.add(before + " -> " + during + " -> " + after);
                if (during == before + 3 && after == before) {
                    return;   // a listener and a connection's two ends; the three unix sockets not
                }
            }
        }
        throw new AssertionError("sockets before, with a TCP listener, its connection's two ends and three unix "
                + "sockets open, and after; wanted +3 then back: " + seen);
    }

    /** A connected pair of unix-domain socket channels, as auto-closeable as one resource. */
    private static final class UnixPair implements AutoCloseable {
        final ServerSocketChannel server;
        final SocketChannel client;
        final SocketChannel accepted;
        final Path path;

        UnixPair() throws IOException {
            path = Files.createTempDirectory("unix").resolve("s");
            server = ServerSocketChannel.open(StandardProtocolFamily.UNIX);
            server.bind(UnixDomainSocketAddress.of(path));
            client = SocketChannel.open(UnixDomainSocketAddress.of(path));
            accepted = server.accept();
        }

        @Override
        public void close() throws IOException {
            accepted.close();
            client.close();
            server.close();
            Files.deleteIfExists(path);
            Files.deleteIfExists(path.getParent());
        }
    }

    private static ProcessMonitor.Sample awaitSample(ProcessMonitor m,
            Predicate<ProcessMonitor.Sample> wanted) throws InterruptedException {
        int seen = 0;
        while (true) {
            List<ProcessMonitor.Sample> all = m.samples();
            for (; seen < all.size(); seen++) {
                if (wanted.test(all.get(seen))) {
                    return all.get(seen);
                }
            }
            Thread.sleep(10);   // the monitor samples every 50 ms; the test's timeout bounds the wait
        }
    }
}
