package org.ardusim.testing;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import org.ardusim.experiment.ExperimentRunner;
import org.ardusim.experiment.config.Backend;
import org.ardusim.experiment.config.ConfigException;
import org.ardusim.experiment.config.ExperimentConfig;

/**
 * One end-to-end run on either backend, for the suites parameterized over {@link Backend}: the same configuration
 * and the same assertions; only what must differ does — SITL gets the binary ({@link Sitl}), a base port of its
 * own inside the runner's test range, and its speed-up (2 cores cannot run many ArduPilot processes at the
 * embedded vehicles' speed-up). {@link #leftovers} checks that a SITL run left no process and no working
 * directory behind.
 */
public final class BackendRuns {
    private final Backend backend;
    private final Set<Path> workDirsBefore;

    private BackendRuns(Backend backend) {
        this.backend = backend;
        this.workDirsBefore = sitlWorkDirs();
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

    /** The SITL processes still running under this JVM and the working directories that appeared since. */
    public List<String> leftovers() {
        List<String> left = ProcessHandle.current().descendants()
                .filter(p -> p.info().command().map(c -> c.endsWith("arducopter")).orElse(false))
                .filter(ProcessHandle::isAlive).map(p -> "process " + p.pid() + " " + p.info().commandLine()
                        .orElse("")).collect(Collectors.toList());
        for (Path d : sitlWorkDirs()) {
            if (!workDirsBefore.contains(d)) {
                left.add("directory " + d);
            }
        }
        return left;
    }

    /** Asserts that nothing of SITL is left (always true for embedded vehicles). */
    public void assertNothingLeft() {
        assertThat(leftovers()).as("SITL processes and working directories left behind").isEmpty();
    }

    /** The SITL launcher's temp roots ({@code ardusim-sitl-*} on /dev/shm and in the temp dir). */
    private static Set<Path> sitlWorkDirs() {
        Set<Path> dirs = new java.util.HashSet<>();
        for (Path root : List.of(Path.of("/dev/shm"), Path.of(System.getProperty("java.io.tmpdir")))) {
            if (!Files.isDirectory(root)) {
                continue;
            }
            try (Stream<Path> s = Files.list(root)) {
                s.filter(p -> p.getFileName().toString().startsWith("ardusim-sitl-")).forEach(dirs::add);
            } catch (IOException e) {
                // unreadable: nothing to compare
            }
        }
        return dirs;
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
