package org.ardusim.time;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * The CPU and policy a pinned thread and the threads it starts really get, read back from the kernel
 * (/proc/thread-self), with util-linux's taskset and chrt doing the work; claims against another JVM that holds a
 * CPU's lock file. Each case pins a thread of its own, never the test's.
 */
@Timeout(value = 60, unit = TimeUnit.SECONDS)
class CpuPinningTest {

    @TempDir
    Path locks;

    /** What the kernel says of the calling thread: the CPUs it may use and its policy (0 other, 3 batch). */
    private record Placement(String cpus, int policy) {
        static Placement ofThisThread() throws IOException {
            Path self = Path.of("/proc/thread-self");
            return new Placement(CpuPinning.field(Files.readString(self.resolve("status")), "Cpus_allowed_list:"),
                    CpuPinning.policyOf(Files.readString(self.resolve("stat"))));
        }
    }

    @BeforeEach
    void onLinux() {
        assumeTrue(System.getProperty("os.name").toLowerCase(Locale.ROOT).contains("linux"),
                "CPU pinning is Linux only; skipped on " + System.getProperty("os.name"));
    }

    @Test
    void readsKernelCpuListsAndThePolicyFieldPastANameWithSpacesAndParentheses() {
        assertThat(CpuPinning.parseCpuList("0-3,8,10-11\n")).containsExactly(0, 1, 2, 3, 8, 10, 11);
        assertThat(CpuPinning.parseCpuList("5")).containsExactly(5);
        StringBuilder stat = new StringBuilder("4242 (uav) (talker 7)) S");
        for (int field = 4; field <= 52; field++) {
            stat.append(' ').append(field == 41 ? 3 : field);
        }
        assertThat(CpuPinning.policyOf(stat + "\n")).isEqualTo(3);
    }

    @Test
    void threadsStartedWhilePinnedRunOnTheClaimedCpuAsBatchAndCloseGivesTheStarterItsCpusBack() throws Exception {
        onThreadOfItsOwn(() -> {
            Placement before = Placement.ofThisThread();
            List<Integer> allowed = CpuPinning.parseCpuList(before.cpus());
            assumeTrue(before.policy() == 0, "the test thread runs on policy " + before.policy() + ", not SCHED_OTHER");
            Placement child;
            int cpu;
            try (CpuPinning pinning = CpuPinning.apply(locks)) {
                cpu = pinning.cpu();
                child = onThreadOfItsOwn(Placement::ofThisThread);
                assertThat(pinning.description()).endsWith(", SCHED_BATCH");
            }
            assertThat(child.policy()).as("a thread started while pinned").isEqualTo(3);
            if (allowed.size() >= 2) {
                assertThat(cpu).as("the highest free CPU").isEqualTo(allowed.get(allowed.size() - 1));
                assertThat(child.cpus()).isEqualTo(Integer.toString(cpu));
            } else {
                assertThat(cpu).isEqualTo(-1);
                assertThat(child.cpus()).isEqualTo(before.cpus());
            }
            assertThat(Placement.ofThisThread()).as("the starter after close").isEqualTo(before);
            assertThat(onThreadOfItsOwn(Placement::ofThisThread)).as("a thread started after close")
                    .isEqualTo(before);
            return null;
        });
    }

    @Test
    void twoRunsInOneProcessTakeDifferentCpusAndOneMoreThanTheCpusIsNotPinned() throws Exception {
        String all = Placement.ofThisThread().cpus();
        List<Integer> allowed = CpuPinning.parseCpuList(all);
        assumeTrue(allowed.size() == 2, "needs a process allowed exactly 2 CPUs (this one: " + all + ")");
        List<CpuPinning> open = new java.util.ArrayList<>();
        try {
            open.add(onThreadOfItsOwn(() -> CpuPinning.apply(locks)));
            open.add(onThreadOfItsOwn(() -> CpuPinning.apply(locks)));
            assertThat(open.get(0).cpu()).isEqualTo(allowed.get(1));
            assertThat(open.get(1).cpu()).isEqualTo(allowed.get(0));
            Placement[] childOfThird = new Placement[1];
            open.add(onThreadOfItsOwn(() -> {
                CpuPinning third = CpuPinning.apply(locks);
                childOfThird[0] = onThreadOfItsOwn(Placement::ofThisThread);
                return third;
            }));
            assertThat(open.get(2).cpu()).isEqualTo(-1);
            assertThat(open.get(2).description()).isEqualTo(
                    "threads not pinned: every CPU of " + all + " is claimed by another run, SCHED_BATCH");
            assertThat(childOfThird[0]).isEqualTo(new Placement(all, 3));
            open.remove(1).close();
            open.add(onThreadOfItsOwn(() -> CpuPinning.apply(locks)));
            assertThat(open.get(2).cpu()).as("a released CPU is free again").isEqualTo(allowed.get(0));
        } finally {
            open.forEach(CpuPinning::close);
        }
    }

    @Test
    void aCpuWhoseLockFileAnotherJvmHoldsIsLeftToIt() throws Exception {
        List<Integer> allowed = CpuPinning.parseCpuList(Placement.ofThisThread().cpus());
        assumeTrue(allowed.size() >= 2, "needs at least 2 CPUs (this process may use " + allowed + ")");
        int highest = allowed.get(allowed.size() - 1);
        Path lockFile = locks.resolve("cpu-" + highest + ".lock");
        String java = ProcessHandle.current().info().command().orElse("java");
        Process holder = new ProcessBuilder(java, "-cp", System.getProperty("java.class.path"),
                HoldLock.class.getName(), lockFile.toString()).redirectErrorStream(true).start();
        try {
            BufferedReader out = new BufferedReader(new InputStreamReader(holder.getInputStream(),
                    StandardCharsets.UTF_8));
            assertThat(out.readLine()).as("the other JVM's first line").isEqualTo("holding " + lockFile);
            int cpu = onThreadOfItsOwn(() -> {
                try (CpuPinning pinning = CpuPinning.apply(locks)) {
                    return pinning.cpu();
                }
            });
            assertThat(cpu).isNotEqualTo(highest).isEqualTo(allowed.get(allowed.size() - 2));
        } finally {
            holder.getOutputStream().close();   // its stdin ends: it exits, and the kernel drops its lock
            assertThat(holder.waitFor(20, TimeUnit.SECONDS)).as("the other JVM exited").isTrue();
        }
        int cpu = onThreadOfItsOwn(() -> {
            try (CpuPinning pinning = CpuPinning.apply(locks)) {
                return pinning.cpu();
            }
        });
        assertThat(cpu).as("once the other JVM is gone").isEqualTo(highest);
    }

    /** Another ArduSim process holding a CPU: locks the file named by its argument until its stdin ends. */
    public static final class HoldLock {
        public static void main(String[] args) throws IOException {
            try (FileChannel c = FileChannel.open(Path.of(args[0]), StandardOpenOption.CREATE,
                    StandardOpenOption.WRITE); var lock = c.lock()) {
                System.out.println("holding " + args[0]);
                System.out.flush();
                while (System.in.read() >= 0) {
                    // until the test closes our stdin
                }
            }
        }
    }

    /** Runs {@code body} on a new thread (so that pinning never touches the test's own) and returns its value. */
    private static <T> T onThreadOfItsOwn(Callable<T> body) throws Exception {
        AtomicReference<T> value = new AtomicReference<>();
        AtomicReference<Throwable> failure = new AtomicReference<>();
        Thread t = new Thread(() -> {
            try {
                value.set(body.call());
            } catch (Throwable e) {
                failure.set(e);
            }
        }, "cpu-pinning-test");
        t.start();
        t.join();
        if (failure.get() instanceof Exception e) {
            throw e;
        }
        if (failure.get() instanceof Error e) {
            throw e;
        }
        return value.get();
    }
}
