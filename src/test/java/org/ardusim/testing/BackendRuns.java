package org.ardusim.testing;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import org.ardusim.experiment.ExperimentRunner;
import org.ardusim.experiment.config.Backend;
import org.ardusim.experiment.config.ConfigException;
import org.ardusim.experiment.config.ExperimentConfig;
import org.ardusim.sitl.SitlLauncher;

/**
 * One end-to-end run on either backend, for the suites parameterized over {@link Backend}: the same configuration
 * and the same assertions; only what must differ does — SITL gets the binary ({@link Sitl}), a base port of its
 * own inside the runner's test range, and its speed-up (2 cores cannot run many ArduPilot processes at the
 * embedded vehicles' speed-up). {@link #leftovers} checks that a SITL run left no process and no working
 * directory behind.
 */
public final class BackendRuns {
    private final Backend backend;
    private final Path workRoot;

    private BackendRuns(Backend backend) {
        this.backend = backend;
        try {
            // this run's SITL directories under a root of its own, so another process's SITL runs never count
            Path shm = Path.of("/dev/shm");
            this.workRoot = backend != Backend.SITL ? null : Files.isDirectory(shm) && Files.isWritable(shm)
                    ? Files.createTempDirectory(shm, "ardusim-test-sitl-") : Files.createTempDirectory("ardusim-test-sitl-");
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
        if (workRoot != null) {
            workRoot.toFile().deleteOnExit();   // (empty) when a test failed before assertNothingLeft
            System.setProperty(SitlLauncher.WORK_ROOT_PROPERTY, workRoot.toString());
        }
    }

    /** Skips (SITL without a binary) or prepares a run on {@code backend}. */
    public static BackendRuns on(Backend backend) {
        Sitl.assumeAvailable(backend);
        return new BackendRuns(backend);
    }

    public Backend backend() {
        return backend;
    }

    /**
     * The configuration: {@code keys}, the backend, and {@code simulation.speedup} = {@code embeddedSpeedup} or
     * {@code sitlSpeedup}.
     */
    public ExperimentConfig config(Map<String, String> keys, double embeddedSpeedup, double sitlSpeedup)
            throws ConfigException {
        Map<String, String> c = new HashMap<>(keys);
        c.put("uavs.backend", backend.name());
        c.put("simulation.speedup", String.valueOf(backend == Backend.SITL ? sitlSpeedup : embeddedSpeedup));
        if (backend == Backend.SITL) {
            c.put("uavs.sitlBinary", Sitl.path());
        }
        return ExperimentConfig.defaults().withAll(c);
    }

    /** A runner for {@code config} on free ports: ephemeral for embedded vehicles, a free range for SITL. */
    public ExperimentRunner runner(ExperimentConfig config) {
        int uavs = Math.max(config.uavs().count(), 10);
        return new ExperimentRunner(config).basePort(backend == Backend.SITL ? Sitl.freeBasePort(uavs) : 0);
    }

    /** The SITL processes still running under this JVM and what is left in this run's SITL directory. */
    public List<String> leftovers() {
        List<String> left = ProcessHandle.current().descendants()
                .filter(p -> p.info().command().map(c -> c.endsWith("arducopter")).orElse(false))
                .filter(ProcessHandle::isAlive).map(p -> "process " + p.pid() + " " + p.info().commandLine()
                        .orElse("")).collect(Collectors.toList());
        if (workRoot != null) {
            try (Stream<Path> s = Files.list(workRoot)) {
                s.forEach(p -> left.add("directory " + p));
            } catch (IOException e) {
                left.add("cannot list " + workRoot + ": " + e.getMessage());
            }
        }
        return left;
    }

    /**
     * Asserts that nothing of SITL is left (no process, no working directory; always true for embedded vehicles),
     * then removes this run's (empty) SITL root.
     */
    public void assertNothingLeft() throws IOException {
        assertThat(leftovers()).as("SITL processes and working directories left behind").isEmpty();
        if (workRoot != null) {
            Files.deleteIfExists(workRoot);
            System.clearProperty(SitlLauncher.WORK_ROOT_PROPERTY);
        }
    }

    /**
     * CPU used by this JVM and its SITL children since {@link #startCpu()}, in seconds; call {@link #sampleCpu()}
     * while the children live (they are gone when the run returns).
     */
    private final Map<Long, Double> childCpuS = new java.util.concurrent.ConcurrentHashMap<>();
    private double jvmCpuAtStartS;

    public void startCpu() {
        jvmCpuAtStartS = cpuS(ProcessHandle.current());
    }

    /** Notes the CPU time of every SITL child now (e.g. from a progress listener, once a second). */
    public void sampleCpu() {
        ProcessHandle.current().descendants().forEach(p -> childCpuS.merge(p.pid(), cpuS(p), Math::max));
    }

    /** {@code [jvm s, children s]} since {@link #startCpu()}. */
    public double[] cpuUsedS() {
        return new double[] {cpuS(ProcessHandle.current()) - jvmCpuAtStartS,
            childCpuS.values().stream().mapToDouble(Double::doubleValue).sum()};
    }

    private static double cpuS(ProcessHandle p) {
        return p.info().totalCpuDuration().map(d -> d.toNanos() / 1e9).orElse(0.0);
    }

    /** The SITL processes under this JVM (to kill one mid-flight): instance {@code -I i}. */
    public static java.util.Optional<ProcessHandle> sitlProcess(int instance) {
        return ProcessHandle.current().descendants().filter(ProcessHandle::isAlive).filter(p -> {
            String[] args = p.info().arguments().orElse(new String[0]);
            for (int k = 0; k + 1 < args.length; k++) {
                if (args[k].equals("-I") && args[k + 1].equals(String.valueOf(instance))) {
                    return p.info().command().map(c -> c.endsWith("arducopter")).orElse(false);
                }
            }
            return false;
        }).findFirst();
    }
}
