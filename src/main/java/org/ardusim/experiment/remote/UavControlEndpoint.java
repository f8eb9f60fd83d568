package org.ardusim.experiment.remote;

import java.io.IOException;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetSocketAddress;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.locks.Condition;
import java.util.concurrent.locks.ReentrantLock;
import java.util.function.Function;
import java.util.function.Supplier;
import org.ardusim.experiment.Emergency;
import org.ardusim.experiment.RealUavStartSignal;
import org.ardusim.experiment.Swarm;
import org.ardusim.experiment.remote.ControlWire.CommandMessage;
import org.ardusim.experiment.remote.ControlWire.Message;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * A real UAV's end of the control channel: broadcasts its status about twice a second (and at once after each
 * command), takes the companion's authenticated commands addressed to it or to all, ignores everything else,
 * and is the runner's {@link RealUavStartSignal}: SETUP (accepted once, when it names this UAV) ends
 * {@link #awaitSetup}, START (after SETUP) ends {@link #awaitStart}; emergencies go to the handler at any time.
 * A command seen twice (the companion resends until acknowledged) is acted on once and acknowledged again.
 * Threads: {@code uav-control-receive}, {@code uav-control-status}; {@link #close} stops both.
 *
 * <p>Duplicates and replays: for each companion session (the last {@value #SESSIONS_KEPT} seen) the endpoint keeps
 * the highest sequence number it acted on. A command with a lower one is stale and ignored
 * ({@link #staleCommands()}); the same one is a resend ({@link #repeatedCommands()}): not acted on again, but the
 * status goes out again, its ack fields naming it; a higher one is acted on and acknowledged. A new session (a restarted companion) starts afresh.
 *
 * <p>The status sent is the supplier's with {@code uavId} set to this endpoint's and the ack fields set to the
 * last command acted on (or refused). When the supplier throws (warned once) or returns null, a status with state
 * {@code UNKNOWN} and nothing known but the ack goes out instead, so the companion still sees acknowledgements.
 */
public final class UavControlEndpoint implements RealUavStartSignal, AutoCloseable {

    /** Milliseconds between two status beacons (one also goes out right after each command). */
    public static final long STATUS_INTERVAL_MS = 500;

    /**
     * Milliseconds between two looks at the stop latch in {@link #awaitSetup}/{@link #awaitStart}: a latch cannot
     * wake a wait on the command, so the wait is cut in slices this long (the command itself ends it at once).
     */
    static final long STOP_CHECK_MS = 50;

    /** Companion sessions whose highest sequence number is remembered (the least recently seen is forgotten). */
    static final int SESSIONS_KEPT = 16;

    private static final Logger LOG = LoggerFactory.getLogger(UavControlEndpoint.class);

    private record Ack(long session, long seq, String text) {
    }

    private final int uavId;
    private final ControlConfig config;
    private final Supplier<UavStatus> status;
    private final Function<Emergency, String> emergency;
    private final DatagramSocket socket;
    private final InetSocketAddress broadcast;
    private final Thread receiver;
    private final Thread beacon;
    private final AtomicBoolean closed = new AtomicBoolean();
    private final AtomicLong rejected = new AtomicLong();
    private final AtomicLong stale = new AtomicLong();
    private final AtomicLong repeated = new AtomicLong();
    private final CompletableFuture<Optional<Swarm>> setup = new CompletableFuture<>();
    private final CompletableFuture<Boolean> start = new CompletableFuture<>();
    private final ReentrantLock lock = new ReentrantLock();
    private final Condition wake = lock.newCondition();
    private boolean sendNow; // guarded by lock
    private volatile Ack ack = new Ack(0, 0, "");

    // the receive thread's own
    private final Map<Long, Ack> lastActedOn = new LinkedHashMap<>(SESSIONS_KEPT, 0.75f, true) {
        @Override
        protected boolean removeEldestEntry(Map.Entry<Long, Ack> eldest) {
            return size() > SESSIONS_KEPT;
        }
    };
    private Swarm acceptedSwarm;
    private boolean started;

    // the status thread's own
    private boolean supplierWarned;
    private boolean sendFailing;

    /**
     * Binds the control port and starts its threads.
     *
     * @param uavId     this UAV's real id
     * @param config    the control channel
     * @param status    the UAV's current status (its ack fields are filled in here); called from the status thread
     * @param emergency runs an emergency, returns the one-line acknowledgement text; called from the receive thread
     * @throws java.io.UncheckedIOException naming the address and port when the port cannot be bound
     */
    public UavControlEndpoint(int uavId, ControlConfig config, Supplier<UavStatus> status,
            Function<Emergency, String> emergency) {
        this.uavId = uavId;
        this.config = config;
        this.status = java.util.Objects.requireNonNull(status, "status");
        this.emergency = java.util.Objects.requireNonNull(emergency, "emergency");
        this.broadcast = new InetSocketAddress(config.broadcast(), config.port());
        this.socket = ControlSockets.open(config, "UAV " + uavId);
        this.receiver = ControlSockets.daemon(() -> ControlSockets.receiveLoop(socket, closed, rejected, "UAV " + uavId,
                (datagram, packet) -> handle(datagram, packet.getSocketAddress())), "uav-control-receive");
        this.beacon = ControlSockets.daemon(this::statusLoop, "uav-control-status");
        receiver.start();
        beacon.start();
    }

    @Override
    public Optional<Swarm> awaitSetup(CountDownLatch stop) throws InterruptedException {
        return await(setup, stop, Optional.empty());
    }

    @Override
    public boolean awaitStart(CountDownLatch stop) throws InterruptedException {
        return await(start, stop, false);
    }

    /**
     * The command's result once it came, {@code stopped} once {@code stop} is counted down (checked first) or the
     * endpoint closed.
     */
    private static <T> T await(CompletableFuture<T> command, CountDownLatch stop, T stopped)
            throws InterruptedException {
        while (stop.getCount() > 0) {
            try {
                return command.get(STOP_CHECK_MS, TimeUnit.MILLISECONDS);
            } catch (TimeoutException e) {
                // look at the stop latch again
            } catch (ExecutionException e) {
                throw new IllegalStateException("never completed exceptionally", e);
            }
        }
        return stopped;
    }

    /** Datagrams on the port that were not ours or failed authentication. */
    public long rejectedDatagrams() {
        return rejected.get();
    }

    /** Authenticated commands ignored because a later one of their companion session was already acted on. */
    public long staleCommands() {
        return stale.get();
    }

    /** Authenticated commands that were resends of the last one acted on: acknowledged again, not acted on. */
    public long repeatedCommands() {
        return repeated.get();
    }

    /**
     * Sends a last status (twice: it is the companion's only news that this UAV ended, e.g. ENDED), closes the
     * socket and waits for both threads to end; a wait in awaitSetup/awaitStart then returns.
     */
    @Override
    public void close() {
        if (!closed.get()) {
            for (int i = 0; i < 2; i++) {
                try {
                    sendStatus();
                } catch (RuntimeException e) {
                    LOG.debug("UAV {}: last status not sent: {}", uavId, e.toString());
                }
            }
        }
        if (closed.compareAndSet(false, true)) {
            socket.close();
            lock.lock();
            try {
                wake.signalAll();
            } finally {
                lock.unlock();
            }
            setup.complete(Optional.empty());
            start.complete(false);
        }
        ControlSockets.join(receiver, beacon);
    }

    private void handle(byte[] datagram, java.net.SocketAddress from) {
        Optional<Message> decoded = ControlWire.decode(datagram, config.key());
        if (decoded.isEmpty()) {
            rejected.incrementAndGet();
            LOG.debug("UAV {}: ignored {} bytes from {}: not an authenticated control datagram", uavId,
                    datagram.length, from);
            return;
        }
        if (!(decoded.get() instanceof CommandMessage c)) {
            return; // a status beacon: another UAV's, or our own looped back
        }
        if (c.target() != ControlWire.TO_ALL && c.target() != uavId) {
            return;
        }
        Ack last = lastActedOn.get(c.session());
        if (last != null && c.seq() < last.seq()) {
            stale.incrementAndGet();
            LOG.debug("UAV {}: ignored stale {} seq {} of session {} (seq {} already acted on)", uavId,
                    c.command(), c.seq(), Long.toHexString(c.session()), last.seq());
            return;
        }
        if (last != null && c.seq() == last.seq()) {
            repeated.incrementAndGet();
            LOG.debug("UAV {}: {} seq {} again: acknowledged again", uavId, c.command(), c.seq());
            ack = last; // the same unless another companion's command came in between
            sendStatusNow();
            return;
        }
        String text = act(c);
        LOG.info("UAV {}: {} (seq {} of companion session {}): {}", uavId, c.command(), c.seq(),
                Long.toHexString(c.session()), text);
        Ack acted = new Ack(c.session(), c.seq(), text);
        lastActedOn.put(c.session(), acted);
        ack = acted;
        sendStatusNow();
    }

    /** Acts on a new command; returns the acknowledgement text. */
    private String act(CommandMessage c) {
        switch (c.command()) {
            case SETUP -> {
                Swarm swarm = c.swarm().orElseThrow();
                if (acceptedSwarm != null) {
                    return "refused: setup already done";
                }
                int index = swarm.indexOf(uavId);
                if (index < 0) {
                    return "refused: UAV " + uavId + " is not in the swarm";
                }
                acceptedSwarm = swarm;
                setup.complete(Optional.of(swarm));
                return "setup accepted: member " + (index + 1) + " of " + swarm.size();
            }
            case START -> {
                if (acceptedSwarm == null) {
                    return "refused: no setup yet";
                }
                if (started) {
                    return "refused: already started";
                }
                started = true;
                start.complete(true);
                return "start accepted";
            }
            default -> {
                Emergency e = c.command().emergency();
                try {
                    String text = emergency.apply(e);
                    return text == null || text.isBlank() ? e + " done" : text;
                } catch (RuntimeException ex) {
                    LOG.warn("UAV {}: emergency {} failed", uavId, e, ex);
                    return "failed: " + (ex.getMessage() == null ? ex.getClass().getSimpleName() : ex.getMessage());
                }
            }
        }
    }

    private void sendStatusNow() {
        lock.lock();
        try {
            sendNow = true;
            wake.signalAll();
        } finally {
            lock.unlock();
        }
    }

    private void statusLoop() {
        long next = System.nanoTime();
        while (true) {
            lock.lock();
            try {
                long left = next - System.nanoTime();
                while (!sendNow && !closed.get() && left > 0) {
                    left = wake.awaitNanos(left);
                }
                sendNow = false;
            } catch (InterruptedException e) {
                return; // nobody interrupts it (close uses the flag); if someone does, it ends
            } finally {
                lock.unlock();
            }
            if (closed.get()) {
                return;
            }
            next = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(STATUS_INTERVAL_MS);
            try {
                sendStatus();
            } catch (RuntimeException e) {
                LOG.warn("UAV {}: status beacon not sent", uavId, e);
            }
        }
    }

    private void sendStatus() {
        byte[] datagram = ControlWire.encodeStatus(currentStatus(), config.key());
        try {
            socket.send(new DatagramPacket(datagram, datagram.length, broadcast));
            if (sendFailing) {
                LOG.info("UAV {}: status beacons to {} go out again", uavId, broadcast);
            }
            sendFailing = false;
        } catch (IOException e) {
            if (!closed.get() && !sendFailing) {
                LOG.warn("UAV {}: status beacon to {} failed (warned once until it works again): {}", uavId,
                        broadcast, e.getMessage());
            }
            sendFailing = true;
        }
    }

    private UavStatus currentStatus() {
        UavStatus s;
        try {
            s = status.get();
        } catch (RuntimeException e) {
            if (!supplierWarned) {
                LOG.warn("UAV {}: the status supplier failed (warned once; UNKNOWN is sent instead)", uavId, e);
                supplierWarned = true;
            }
            s = null;
        }
        Ack a = ack;
        if (s == null) {
            return new UavStatus(uavId, "UNKNOWN", Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN, "",
                    false, -1, Double.NaN, "", "", a.session(), a.seq(), a.text());
        }
        return new UavStatus(uavId, s.state(), s.latDeg(), s.lonDeg(), s.altRelM(), s.headingDeg(), s.speedMps(),
                s.mode(), s.armed(), s.batteryPercent(), s.batteryVolts(), s.protocol(), s.protocolState(),
                a.session(), a.seq(), a.text());
    }

    @Override
    public String toString() {
        return "control endpoint of UAV " + uavId + " on port " + config.port();
    }
}
