package org.ardusim.sitl;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Collections;
import java.util.Comparator;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.stream.Stream;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Starts one ArduCopter SITL process per UAV and owns them until {@link #close()}: each in its own working
 * directory under a fresh temp root (on /dev/shm when writable: a RAM disk, no root needed), started
 * directly by the JVM (SITL exits when its parent does, so never through a shell), at most
 * {@code parallelism} at a time, each awaited until it listens. Close, a start failure, and JVM shutdown
 * (Ctrl-C: a shutdown hook) all kill every child and delete the temp root.
 */
public final class SitlLauncher implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(SitlLauncher.class);
    private static final Duration GRACE = Duration.ofSeconds(2);
    /**
     * ArduSim's SITL parameters (a resource beside this class): the airframe, the calibration values SITL's
     * pre-arm checks ask for, deterministic sensors, no RC/GCS failsafes, logging off. Written into the temp
     * root at start and passed first in {@code --defaults}.
     */
    public static final String BUILT_IN_DEFAULTS = "copter.parm";

    private final SitlOptions options;
    private final Path root;
    private final List<SitlInstance> instances = Collections.synchronizedList(new ArrayList<>());
    private final Thread hook;
    private volatile boolean closed;

    private SitlLauncher(SitlOptions options, Path root) {
        this.options = options;
        this.root = root;
        this.hook = new Thread(this::closeQuietly, "sitl-shutdown");
    }

    /**
     * Launches every instance and returns once all listen.
     *
     * @throws SitlException when a port is in use, a process exits early or does not listen in time; every
     *                       process already started is killed and the temp root deleted first
     */
    public static SitlLauncher start(SitlOptions o) throws SitlException {
        for (int i = 0; i < o.count(); i++) {
            for (int p : SitlCommandLine.portsOf(o, i)) {
                checkFree(p, i);
            }
        }
        Path root;
        try {
            root = Files.createTempDirectory(workRoot(o), "ardusim-sitl-");
        } catch (IOException e) {
            throw new SitlException("cannot create a working directory for SITL: " + e.getMessage(), e);
        }
        SitlLauncher l = new SitlLauncher(o, root);
        Runtime.getRuntime().addShutdownHook(l.hook);
        try {
            writeBuiltInDefaults(root.resolve(BUILT_IN_DEFAULTS));
            l.launchAll();
            return l;
        } catch (SitlException | RuntimeException e) {
            l.close();
            throw e;
        }
    }

    /** ArduSim's SITL parameters, as shipped in the jar. */
    public static String builtInDefaultsText() {
        try (var in = SitlLauncher.class.getResourceAsStream(BUILT_IN_DEFAULTS)) {
            if (in == null) {
                throw new IllegalStateException("resource " + BUILT_IN_DEFAULTS + " missing beside "
                        + SitlLauncher.class.getName());
            }
            return new String(in.readAllBytes(), java.nio.charset.StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    private static void writeBuiltInDefaults(Path file) throws SitlException {
        try {
            Files.writeString(file, builtInDefaultsText());
        } catch (IOException e) {
            throw new SitlException("cannot write SITL's parameters into " + file + ": " + e.getMessage(), e);
        }
    }

    /** System property naming the parent of the SITL working directories when the options give none. */
    public static final String WORK_ROOT_PROPERTY = "ardusim.sitl.workRoot";

    private static Path workRoot(SitlOptions o) throws SitlException {
        if (o.workRoot() != null) {
            return o.workRoot();
        }
        String property = System.getProperty(WORK_ROOT_PROPERTY);
        if (property != null && !property.isBlank()) {
            try {
                return Files.createDirectories(Path.of(property));
            } catch (IOException e) {
                throw new SitlException(WORK_ROOT_PROPERTY + " " + property + ": " + e.getMessage(), e);
            }
        }
        Path shm = Path.of("/dev/shm");
        if (Files.isDirectory(shm) && Files.isWritable(shm)) {
            return shm;
        }
        return Path.of(System.getProperty("java.io.tmpdir"));
    }

    /**
     * The first base port from {@code from} upwards (in steps of 10) whose ports for {@code count} instances are
     * all free now — for "any free ports" ({@code --base-port 0}). Another process may take them before SITL
     * binds them; SITL then fails with "bind failed", named in the start error.
     *
     * @throws SitlException when no such range exists below 65535
     */
    public static int freeBasePort(int count, int from) throws SitlException {
        for (int base = from; base + 10L * (count - 1) + 5 <= 65535; base += 10) {
            if (rangeFree(base, count)) {
                return base;
            }
        }
        throw new SitlException("no free TCP port range for " + count + " SITL instances from port " + from);
    }

    private static boolean rangeFree(int base, int count) {
        SitlOptions o = SitlOptions.of(Path.of("arducopter"), count).withBasePort(base);
        for (int i = 0; i < count; i++) {
            for (int p : SitlCommandLine.portsOf(o, i)) {
                try (ServerSocket s = new ServerSocket(p, 1, InetAddress.getLoopbackAddress())) {
                    s.getLocalPort();
                } catch (IOException e) {
                    return false;
                }
            }
        }
        return true;
    }

    private static void checkFree(int port, int uav) throws SitlException {
        try (ServerSocket s = new ServerSocket(port, 1, InetAddress.getLoopbackAddress())) {
            s.getLocalPort();
        } catch (IOException e) {
            throw new SitlException("TCP port " + port + " needed by SITL UAV " + uav
                    + " is already in use (another SITL or ArduSim running? choose another base port)");
        }
    }

    private void launchAll() throws SitlException {
        AtomicInteger n = new AtomicInteger();
        ExecutorService pool = Executors.newFixedThreadPool(Math.min(options.parallelism(), options.count()), r -> {
            Thread t = new Thread(r, "sitl-start-" + n.incrementAndGet());
            t.setDaemon(true);
            return t;
        });
        try {
            List<Future<SitlInstance>> started = new ArrayList<>();
            for (int i = 0; i < options.count(); i++) {
                int uav = i;
                started.add(pool.submit(() -> launch(uav)));
            }
            for (Future<SitlInstance> f : started) {
                try {
                    f.get();
                } catch (ExecutionException e) {
                    Throwable c = e.getCause();
                    if (c instanceof SitlException s) {
                        throw s;
                    }
                    throw new SitlException("SITL start failed: " + c, c);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    throw new SitlException("interrupted while starting SITL");
                }
            }
        } finally {
            pool.shutdownNow();
        }
    }

    private SitlInstance launch(int i) throws SitlException, IOException {
        if (closed) {
            throw new SitlException("launcher closed");
        }
        Path dir = Files.createDirectory(root.resolve("uav-" + i));
        Path overrides = dir.resolve("ardusim-uav" + i + ".parm");
        Files.writeString(overrides, SitlCommandLine.overrideFileText(options, i));
        Path logDir = options.logDir() != null ? Files.createDirectories(options.logDir()) : dir;
        Path log = logDir.resolve("sitl-" + i + ".log");
        List<String> cmd = SitlCommandLine.command(options, i, root.resolve(BUILT_IN_DEFAULTS), overrides);
        ProcessBuilder pb = new ProcessBuilder(cmd).directory(dir.toFile()).redirectErrorStream(true);
        pb.redirectInput(ProcessBuilder.Redirect.PIPE);
        LOG.debug("UAV {}: {}", i, String.join(" ", cmd));
        Process p;
        try {
            p = pb.start();
        } catch (IOException e) {
            throw new SitlException("UAV " + i + ": cannot run " + options.binary() + ": " + e.getMessage(), e);
        }
        SitlInstance s = new SitlInstance(i, SitlCommandLine.port(options, i), dir, log, p);
        instances.add(s);
        if (closed) {
            s.destroy(GRACE);
            throw new SitlException("launcher closed");
        }
        CompletableFuture<Void> up = s.listening();
        try {
            up.get(options.startTimeout().toMillis(), TimeUnit.MILLISECONDS);
        } catch (ExecutionException e) {
            throw e.getCause() instanceof SitlException se ? se : new SitlException(e.getCause().toString());
        } catch (TimeoutException e) {
            throw new SitlException("UAV " + i + ": SITL did not listen on port " + s.port() + " within "
                    + options.startTimeout().toSeconds() + " s; last output:\n" + s.lastOutput());
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new SitlException("interrupted while waiting for SITL UAV " + i);
        }
        LOG.info("UAV {}: SITL pid {} listening on tcp:127.0.0.1:{}", i, s.pid(), s.port());
        return s;
    }

    /** The instances, in UAV order. */
    public List<SitlInstance> instances() {
        synchronized (instances) {
            List<SitlInstance> l = new ArrayList<>(instances);
            l.sort(Comparator.comparingInt(SitlInstance::index));
            return l;
        }
    }

    /** The MAVLink TCP port of UAV i. */
    public int port(int i) {
        return SitlCommandLine.port(options, i);
    }

    /** The temp root holding every working directory (deleted by {@link #close()}). */
    public Path root() {
        return root;
    }

    /** Kills every child (and their children), deletes the temp root. Idempotent, callable from any thread. */
    @Override
    public void close() {
        closeQuietly();
        if (Thread.currentThread() != hook) {
            try {
                Runtime.getRuntime().removeShutdownHook(hook);
            } catch (IllegalStateException e) {
                // the JVM is shutting down: the hook runs or ran
            }
        }
    }

    private synchronized void closeQuietly() {
        if (closed) {
            return;
        }
        closed = true;
        List<SitlInstance> all;
        synchronized (instances) {
            all = new ArrayList<>(instances);
        }
        all.forEach(SitlInstance::terminate);
        all.forEach(s -> s.awaitDeath(GRACE));
        deleteTree(root);
    }

    private static void deleteTree(Path p) {
        if (!Files.exists(p)) {
            return;
        }
        try (Stream<Path> s = Files.walk(p)) {
            s.sorted(Comparator.reverseOrder()).forEach(q -> {
                try {
                    Files.deleteIfExists(q);
                } catch (IOException e) {
                    throw new UncheckedIOException(e);
                }
            });
        } catch (IOException | UncheckedIOException e) {
            LOG.warn("could not delete {}: {}", p, e.getMessage());
        }
    }
}
