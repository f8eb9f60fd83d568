package org.ardusim.experiment.remote;

import java.io.IOException;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetSocketAddress;
import java.security.SecureRandom;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.Optional;
import java.util.OptionalInt;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.locks.Condition;
import java.util.concurrent.locks.ReentrantLock;
import org.ardusim.experiment.Swarm;
import org.ardusim.experiment.remote.ControlWire.CommandMessage;
import org.ardusim.experiment.remote.ControlWire.Message;
import org.ardusim.experiment.remote.ControlWire.StatusMessage;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The PC companion's end of the control channel: hears the UAVs' status beacons, keeps the last one of each, and
 * sends them commands (to all, or to one), resending each until it is acknowledged. Datagrams that are not
 * authenticated with the key (another program's, or a companion with another key) are counted and ignored.
 * Threads: one receiver ({@code companion-receive}) and one resender ({@code companion-resend}); {@link #close}
 * stops both.
 *
 * <p>Each station is one session (a random non-zero number) and numbers its commands 1, 2, 3, …; a UAV
 * acknowledges command {@code seq} when its status names this session and a sequence number of at least
 * {@code seq} (a UAV that acted on a later command ignores the earlier one as stale, so resending it is useless).
 * Every command is broadcast: with target -1 to all, or with the UAV's id. A command goes out at once, then again
 * every {@value #RESEND_INTERVAL_MS} ms while a target has not acknowledged it, for {@value #RESEND_WINDOW_MS} ms
 * (the UAVs that did acknowledge it acknowledge it again); acknowledgements are taken {@value #ACK_GRACE_MS} ms
 * longer.
 */
public final class CompanionStation implements AutoCloseable {

    /** Seconds a UAV must have been heard within to be part of the swarm a SETUP names. */
    public static final double SWARM_WINDOW_S = 5;

    /** Milliseconds between two transmissions of a command not yet acknowledged by all its targets. */
    public static final long RESEND_INTERVAL_MS = 200;

    /** Milliseconds after its first transmission during which a command is resent. */
    public static final long RESEND_WINDOW_MS = 5_000;

    /** Milliseconds after the resend window during which acknowledgements still count (a late status beacon). */
    public static final long ACK_GRACE_MS = 1_000;

    private static final Logger LOG = LoggerFactory.getLogger(CompanionStation.class);

    private final ControlConfig config;
    private final DatagramSocket socket;
    private final InetSocketAddress broadcast;
    private final long session;
    private final Thread receiver;
    private final Thread resender;
    private final AtomicBoolean closed = new AtomicBoolean();
    private final AtomicLong rejected = new AtomicLong();
    private final AtomicLong version = new AtomicLong();
    private final ReentrantLock lock = new ReentrantLock();
    private final Condition ticketsChanged = lock.newCondition();
    private final TreeMap<Integer, HeardUav> heard = new TreeMap<>(); // guarded by lock
    private final List<Ticket> active = new ArrayList<>(); // guarded by lock
    private long lastSeq; // guarded by lock

    /** Binds the control port and starts its threads; an UncheckedIOException naming the port when it cannot. */
    public CompanionStation(ControlConfig config) {
        this.config = config;
        this.broadcast = new InetSocketAddress(config.broadcast(), config.port());
        SecureRandom random = new SecureRandom();
        long s;
        do {
            s = random.nextLong();
        } while (s == 0);
        this.session = s;
        this.socket = ControlSockets.open(config, "companion");
        this.receiver = ControlSockets.daemon(() -> ControlSockets.receiveLoop(socket, closed, rejected, "companion",
                this::handle), "companion-receive");
        this.resender = ControlSockets.daemon(this::resendLoop, "companion-resend");
        receiver.start();
        resender.start();
        LOG.debug("companion: control channel on port {}, session {}", config.port(), Long.toHexString(session));
    }

    /** The UAVs heard so far, sorted by id (a UAV stays listed; see {@link HeardUav#secondsSinceSeen}). */
    public List<HeardUav> uavs() {
        lock.lock();
        try {
            return List.copyOf(heard.values());
        } finally {
            lock.unlock();
        }
    }

    /** Grows whenever {@link #uavs()} changes (a status arrived): for views that repaint on change. */
    public long version() {
        return version.get();
    }

    /** This station's session number (random, non-zero), which the UAVs' acknowledgements name. */
    public long session() {
        return session;
    }

    /**
     * Sends {@code command} to UAV {@code target}, or to every UAV heard when empty. SETUP names the swarm: every
     * UAV heard in the last {@link #SWARM_WINDOW_S} seconds, with its last position.
     *
     * <p>To all: the ticket waits for every UAV heard in the last {@link #SWARM_WINDOW_S} seconds, whatever the
     * command (a UAV heard earlier still gets the broadcast and may act on it, but is not waited for). To one: the
     * UAV must have been heard at some time (an emergency goes to a UAV gone quiet too); a SETUP to one names the
     * UAVs heard in the window and that one.
     *
     * @throws IllegalStateException when no UAV is heard (nothing to send to), or the target is not heard, or the
     *                               station is closed
     */
    public CommandTicket send(ControlCommand command, OptionalInt target) {
        Objects.requireNonNull(command, "command");
        Objects.requireNonNull(target, "target");
        lock.lock();
        try {
            if (closed.get()) {
                throw new IllegalStateException("companion: the control channel is closed, " + command + " not sent");
            }
            long now = System.nanoTime();
            TreeMap<Integer, HeardUav> recent = new TreeMap<>();
            heard.forEach((id, h) -> {
                if (h.secondsSinceSeen(now) <= SWARM_WINDOW_S) {
                    recent.put(id, h);
                }
            });
            Set<Integer> targets;
            if (target.isPresent()) {
                int id = target.getAsInt();
                HeardUav h = heard.get(id);
                if (h == null) {
                    throw new IllegalStateException("UAV " + id + " has not been heard: " + command + " not sent");
                }
                targets = Set.of(id);
                recent.putIfAbsent(id, h);
            } else {
                if (recent.isEmpty()) {
                    throw new IllegalStateException(String.format(Locale.ROOT,
                            "no UAV heard in the last %.0f s: %s not sent", SWARM_WINDOW_S, command));
                }
                targets = new TreeSet<>(recent.keySet());
            }
            Optional<Swarm> swarm = Optional.empty();
            if (command == ControlCommand.SETUP) {
                List<Swarm.Member> members = new ArrayList<>();
                recent.forEach((id, h) -> members.add(new Swarm.Member(id, h.status().latDeg(), h.status().lonDeg())));
                swarm = Optional.of(new Swarm(members));
            }
            long seq = ++lastSeq;
            int wireTarget = target.isPresent() ? target.getAsInt() : ControlWire.TO_ALL;
            byte[] datagram = ControlWire.encodeCommand(new CommandMessage(session, seq, wireTarget, command, swarm),
                    config.key());
            Ticket ticket = new Ticket(command, session, seq, targets, datagram, now,
                    TimeUnit.MILLISECONDS.toNanos(RESEND_WINDOW_MS), TimeUnit.MILLISECONDS.toNanos(ACK_GRACE_MS),
                    TimeUnit.MILLISECONDS.toNanos(RESEND_INTERVAL_MS));
            // sent under the lock: the first transmissions leave in sequence order (a UAV ignores a lower seq)
            transmit(ticket);
            active.add(ticket);
            ticketsChanged.signalAll();
            LOG.info("companion: {} sent{}", ticket, swarm.map(w -> " naming a swarm of " + w.size()).orElse(""));
            return ticket;
        } finally {
            lock.unlock();
        }
    }

    /** Datagrams on the port that were not ours or failed authentication. */
    public long rejectedDatagrams() {
        return rejected.get();
    }

    /** Closes the socket, ends every ticket still open and waits for both threads to end. */
    @Override
    public void close() {
        if (closed.compareAndSet(false, true)) {
            socket.close();
            List<Ticket> open;
            lock.lock();
            try {
                open = new ArrayList<>(active);
                active.clear();
                ticketsChanged.signalAll();
            } finally {
                lock.unlock();
            }
            open.forEach(Ticket::end);
        }
        ControlSockets.join(receiver, resender);
    }

    private void transmit(Ticket t) {
        byte[] d = t.datagram();
        try {
            socket.send(new DatagramPacket(d, d.length, broadcast));
        } catch (IOException e) {
            if (!closed.get() && !t.sendFailureLogged) {
                t.sendFailureLogged = true;
                LOG.warn("companion: sending {} to {} failed (it is resent): {}", t, broadcast, e.getMessage());
            }
        }
    }

    private void handle(byte[] datagram, DatagramPacket packet) {
        Optional<Message> decoded = ControlWire.decode(datagram, config.key());
        if (decoded.isEmpty()) {
            rejected.incrementAndGet();
            LOG.debug("companion: ignored {} bytes from {}: not an authenticated control datagram", datagram.length,
                    packet.getSocketAddress());
            return;
        }
        if (!(decoded.get() instanceof StatusMessage m)) {
            return; // a command: our own looped back, or another companion's
        }
        UavStatus s = m.status();
        List<Ticket> open;
        lock.lock();
        try {
            heard.put(s.uavId(), new HeardUav(s, System.nanoTime(), packet.getAddress()));
            version.incrementAndGet();
            open = new ArrayList<>(active);
        } finally {
            lock.unlock();
        }
        for (Ticket t : open) {
            t.onStatus(s);
        }
    }

    private void resendLoop() {
        while (!closed.get()) {
            List<Ticket> due = new ArrayList<>();
            List<Ticket> over = new ArrayList<>();
            lock.lock();
            try {
                long now = System.nanoTime();
                long wakeIn = TimeUnit.SECONDS.toNanos(60);
                for (Iterator<Ticket> it = active.iterator(); it.hasNext(); ) {
                    Ticket t = it.next();
                    if (t.complete()) {
                        it.remove();
                    } else if (t.over(now)) {
                        it.remove();
                        over.add(t);
                    } else if (t.resending(now)) {
                        if (now - t.nextResendNanos >= 0) {
                            due.add(t);
                            t.nextResendNanos = now + TimeUnit.MILLISECONDS.toNanos(RESEND_INTERVAL_MS);
                        }
                        wakeIn = Math.min(wakeIn, t.nextResendNanos - now);
                    } else {
                        wakeIn = Math.min(wakeIn, t.endNanos() - now);
                    }
                }
                if (due.isEmpty() && over.isEmpty() && !closed.get() && wakeIn > 0) {
                    ticketsChanged.awaitNanos(wakeIn); // send() and close() wake it early
                }
            } catch (InterruptedException e) {
                return; // nobody interrupts it (close uses the flag); if someone does, it ends
            } finally {
                lock.unlock();
            }
            for (Ticket t : over) {
                t.end();
                LOG.warn("companion: {} not acknowledged by UAV(s) {} within {} ms", t, t.missing(),
                        RESEND_WINDOW_MS + ACK_GRACE_MS);
            }
            for (Ticket t : due) {
                transmit(t);
            }
        }
    }

    @Override
    public String toString() {
        return "companion control station on port " + config.port();
    }
}
