package org.ardusim.sitl;

import java.io.BufferedReader;
import java.io.BufferedWriter;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayDeque;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * One running SITL process: its working directory, its TCP port, and a reader thread (owned by this
 * instance, it ends when the process's output closes) that copies the output to the log file and completes
 * {@link #listening()} when SITL prints that it waits for a connection.
 */
public final class SitlInstance {
    /** What SITL prints once its first TCP port listens (it simulates nothing until a client connects). */
    public static final String READY_MARKER = "Waiting for connection";
    private static final Logger LOG = LoggerFactory.getLogger(SitlInstance.class);

    private final int index;
    private final int port;
    private final Path workDir;
    private final Path logFile;
    private final Process process;
    private final Thread reader;
    private final CompletableFuture<Void> listening = new CompletableFuture<>();
    private final ArrayDeque<String> lastLines = new ArrayDeque<>();

    SitlInstance(int index, int port, Path workDir, Path logFile, Process process) {
        this.index = index;
        this.port = port;
        this.workDir = workDir;
        this.logFile = logFile;
        this.process = process;
        this.reader = new Thread(this::readOutput, "sitl-out-" + index);
        this.reader.setDaemon(true);
        this.reader.start();
    }

    private void readOutput() {
        try (BufferedReader in = new BufferedReader(new InputStreamReader(process.getInputStream(),
                StandardCharsets.UTF_8));
             BufferedWriter log = Files.newBufferedWriter(logFile, StandardCharsets.UTF_8)) {
            String line;
            while ((line = in.readLine()) != null) {
                log.write(line);
                log.newLine();
                log.flush();   // SITL says little after its start; the run copies this file while it runs
                synchronized (lastLines) {
                    lastLines.addLast(line);
                    if (lastLines.size() > 20) {
                        lastLines.removeFirst();
                    }
                }
                if (!listening.isDone() && line.contains(READY_MARKER)) {
                    listening.complete(null);
                }
            }
        } catch (IOException e) {
            LOG.debug("UAV {}: SITL output: {}", index, e.toString());
        } finally {
            if (!listening.isDone()) {
                int code = -1;
                try {
                    if (process.waitFor(5, TimeUnit.SECONDS)) {
                        code = process.exitValue();
                    }
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
                listening.completeExceptionally(new SitlException(exitMessage(code)));
            }
        }
    }

    private String exitMessage(int code) {
        String tail = lastOutput();
        String why = tail.contains("bind failed") ? " (TCP port " + port + " or the next ones are in use)" : "";
        return "UAV " + index + ": arducopter exited" + (code >= 0 ? " with code " + code : "")
                + " before listening on port " + port + why + "; last output:\n" + tail;
    }

    /** The last lines SITL printed (at most 20). */
    public String lastOutput() {
        synchronized (lastLines) {
            return String.join("\n", lastLines);
        }
    }

    /** Completes when the port listens; fails when the process exits first. */
    public CompletableFuture<Void> listening() {
        return listening;
    }

    public int index() {
        return index;
    }

    /** The MAVLink TCP port to connect the Controller to. */
    public int port() {
        return port;
    }

    public Path workDir() {
        return workDir;
    }

    public Path logFile() {
        return logFile;
    }

    public long pid() {
        return process.pid();
    }

    public boolean isAlive() {
        return process.isAlive();
    }

    /** The exit code once the process has ended (a signal shows as 128 + its number), else empty. */
    public java.util.Optional<Integer> exitCode() {
        return process.isAlive() ? java.util.Optional.empty() : java.util.Optional.of(process.exitValue());
    }

    /** Kills the process and its descendants (TERM, then KILL after {@code grace}); waits for the reader. */
    void destroy(Duration grace) {
        terminate();
        awaitDeath(grace);
    }

    /** Sends TERM to the process and its descendants, without waiting. */
    void terminate() {
        process.descendants().forEach(ProcessHandle::destroy);
        process.destroy();
    }

    /** Waits up to {@code grace} for the process to end, then kills it; waits for the output reader. */
    void awaitDeath(Duration grace) {
        try {
            if (!process.waitFor(grace.toMillis(), TimeUnit.MILLISECONDS)) {
                process.descendants().forEach(ProcessHandle::destroyForcibly);
                process.destroyForcibly();
                process.waitFor(5, TimeUnit.SECONDS);
            }
            reader.join(5000);
        } catch (InterruptedException e) {
            process.destroyForcibly();
            Thread.currentThread().interrupt();
        }
    }

    @Override
    public String toString() {
        return "SITL UAV " + index + " pid " + process.pid() + " on tcp:127.0.0.1:" + port;
    }
}
