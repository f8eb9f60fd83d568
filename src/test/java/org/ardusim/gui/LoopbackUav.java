package org.ardusim.gui;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.UnknownHostException;
import java.time.Duration;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.function.BooleanSupplier;
import org.ardusim.experiment.Emergency;
import org.ardusim.experiment.Swarm;
import org.ardusim.experiment.remote.ControlConfig;
import org.ardusim.experiment.remote.ControlKey;
import org.ardusim.experiment.remote.UavControlEndpoint;
import org.ardusim.experiment.remote.UavStatus;

/**
 * A stand-in for a real UAV in companion tests: a real {@link UavControlEndpoint} on the loopback broadcast
 * address, whose status is the state the test sets (WAITING_SETUP, then SETUP and READY_TO_START as the setup
 * command arrives, TEST_IN_PROGRESS after start, as the real runner goes), and whose emergency handler records
 * what it was asked. One thread ({@code test-uav-N}) waits for setup and start; {@link #close} stops it.
 */
public final class LoopbackUav implements AutoCloseable {
    /** The only broadcast address companion tests use. */
    public static final InetAddress BROADCAST = loopbackBroadcast();

    private final int id;
    private final double latDeg;
    private final double lonDeg;
    private volatile String state = "WAITING_SETUP";
    private final List<Emergency> emergencies = new CopyOnWriteArrayList<>();
    private final CompletableFuture<Swarm> swarm = new CompletableFuture<>();
    private final CompletableFuture<Void> started = new CompletableFuture<>();
    private final CountDownLatch stop = new CountDownLatch(1);
    private final UavControlEndpoint endpoint;
    private final Thread lifecycle;
    private boolean closed;

    public LoopbackUav(int id, ControlConfig config, double latDeg, double lonDeg) {
        this(id, config, latDeg, lonDeg, "WAITING_SETUP");
    }

    public LoopbackUav(int id, ControlConfig config, double latDeg, double lonDeg, String initialState) {
        this.id = id;
        this.latDeg = latDeg;
        this.lonDeg = lonDeg;
        this.state = initialState;
        endpoint = new UavControlEndpoint(id, config, this::status, this::emergency);
        lifecycle = new Thread(this::lifecycle, "test-uav-" + id);
        lifecycle.start();
    }

    /** A control channel on loopback: the loopback broadcast, a free port, a test passphrase. */
    public static ControlConfig loopbackConfig() {
        return new ControlConfig(BROADCAST, freeUdpPort(), null, ControlKey.fromPassphrase("companion tests"));
    }

    /** A UDP port nobody uses now (bound and released). */
    public static int freeUdpPort() {
        try (DatagramSocket s = new DatagramSocket(0, InetAddress.getLoopbackAddress())) {
            return s.getLocalPort();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    private static InetAddress loopbackBroadcast() {
        try {
            return InetAddress.getByAddress(new byte[] {127, (byte) 255, (byte) 255, (byte) 255});
        } catch (UnknownHostException e) {
            throw new IllegalStateException(e);
        }
    }

    private void lifecycle() {
        try {
            Optional<Swarm> s = endpoint.awaitSetup(stop);
            if (s.isEmpty()) {
                return;
            }
            state = "SETUP";
            swarm.complete(s.get());
            state = "READY_TO_START";
            if (!endpoint.awaitStart(stop)) {
                return;
            }
            state = "TEST_IN_PROGRESS";
            started.complete(null);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private UavStatus status() {
        return new UavStatus(id, state, latDeg, lonDeg, state.equals("TEST_IN_PROGRESS") ? 12.5 : 0, 90, 0,
                "GUIDED", state.equals("TEST_IN_PROGRESS"), 87, 12.4, "none", "", 0, 0, "");
    }

    private String emergency(Emergency e) {
        emergencies.add(e);
        state = "EMERGENCY";
        return e + " sent";
    }

    public int id() {
        return id;
    }

    public void setState(String s) {
        state = s;
    }

    public String state() {
        return state;
    }

    /** The emergencies the handler was called with, in order. */
    public List<Emergency> emergencies() {
        return List.copyOf(emergencies);
    }

    /** Completes with the swarm the setup command named (awaitSetup returned). */
    public CompletableFuture<Swarm> swarm() {
        return swarm;
    }

    /** Completes when awaitStart returned true. */
    public CompletableFuture<Void> started() {
        return started;
    }

    @Override
    public synchronized void close() throws InterruptedException {
        if (closed) {
            return;
        }
        closed = true;
        stop.countDown();
        lifecycle.join(Duration.ofSeconds(10).toMillis());
        endpoint.close();
    }

    /** Waits until {@code condition} holds; fails naming {@code what} after {@code timeout}. */
    public static void await(String what, Duration timeout, BooleanSupplier condition) {
        long deadline = System.nanoTime() + timeout.toNanos();
        while (!condition.getAsBoolean()) {
            if (System.nanoTime() > deadline) {
                throw new AssertionError("timed out after " + timeout.toMillis() + " ms waiting for " + what);
            }
            try {
                Thread.sleep(5); // polling interval of the condition, not a synchronisation
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new AssertionError("interrupted waiting for " + what);
            }
        }
    }
}
