package org.ardusim.experiment.realuav;

import static org.assertj.core.api.Assumptions.assumeThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;

/**
 * A pseudo-terminal joined to a TCP port on 127.0.0.1 by socat ({@code socat PTY,link=...,raw,echo=0
 * TCP:127.0.0.1:port}): the serial side of a "Pixhawk" that is really an embedded vehicle. Close kills socat.
 * Tests that need it are skipped, saying so, when socat is missing, but fail when env CI=true.
 */
public final class PtyBridge implements AutoCloseable {
    private final Process process;
    private final Path link;

    private PtyBridge(Process process, Path link) {
        this.process = process;
        this.link = link;
    }

    /** The PTY's symbolic link (what the uav role is given as its serial port). */
    public Path path() {
        return link;
    }

    /** True when socat is on the PATH. */
    public static boolean socatAvailable() {
        for (String dir : System.getenv().getOrDefault("PATH", "").split(java.io.File.pathSeparator)) {
            if (Files.isExecutable(Path.of(dir, "socat"))) {
                return true;
            }
        }
        return false;
    }

    /** Skips the calling test (or fails it under CI=true) when socat is missing. */
    public static void requireSocat() {
        if (!socatAvailable()) {
            if ("true".equalsIgnoreCase(System.getenv("CI"))) {
                throw new AssertionError("socat is missing but CI=true: install socat (.ci/run does)");
            }
            assumeThat(false).as("socat is not installed: PTY serial tests skipped").isTrue();
        }
    }

    /** Starts socat and waits (up to 10 s) for the PTY link to appear. */
    public static PtyBridge toTcp(Path dir, String name, int tcpPort) throws IOException, InterruptedException {
        Path link = dir.resolve(name);
        Process p = new ProcessBuilder("socat", "PTY,link=" + link + ",raw,echo=0", "TCP:127.0.0.1:" + tcpPort)
                .redirectErrorStream(true)
                .redirectOutput(dir.resolve(name + ".socat.log").toFile())
                .start();
        PtyBridge b = new PtyBridge(p, link);
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
        while (!Files.exists(link)) {
            if (!p.isAlive() || System.nanoTime() > deadline) {
                b.close();
                throw new IOException("socat did not create " + link + ": "
                        + Files.readString(dir.resolve(name + ".socat.log")));
            }
            Thread.sleep(20);
        }
        return b;
    }

    @Override
    public void close() {
        process.destroy();
        try {
            if (!process.waitFor(3, TimeUnit.SECONDS)) {
                process.destroyForcibly();
                process.waitFor(3, TimeUnit.SECONDS);
            }
        } catch (InterruptedException e) {
            process.destroyForcibly();
            Thread.currentThread().interrupt();
        }
    }
}
