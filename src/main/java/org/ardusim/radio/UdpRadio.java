package org.ardusim.radio;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetSocketAddress;
import java.net.SocketException;
import java.time.Duration;
import java.util.ArrayDeque;
import java.util.Arrays;
import java.util.Optional;
import java.util.concurrent.locks.ReentrantLock;
import org.ardusim.time.ClockCondition;
import org.ardusim.time.ExperimentClock;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The radio of a real UAV: UDP broadcast on the WiFi network. One receiver thread per radio reads
 * datagrams into a reception queue bounded in bytes; the real medium does carrier sensing and
 * collisions, so only sent, potentially received (valid datagrams from other UAVs), dropped at a
 * full buffer, delivered, left in buffer and foreign datagrams are counted. The UAV's own
 * broadcasts, looped back by the network stack, are recognised by the sender id and ignored.
 * Waits go through the UAV's experiment clock (wall time on a real UAV).
 */
public final class UdpRadio implements Radio {

    private static final Logger LOG = LoggerFactory.getLogger(UdpRadio.class);

    private final UdpRadioConfig config;
    private final DatagramSocket socket;
    private final InetSocketAddress target;
    private final Thread receiver;
    private final ReentrantLock lock = new ReentrantLock();
    private final ExperimentClock clock;
    private final ClockCondition arrived;
    private final ArrayDeque<byte[]> queue = new ArrayDeque<>();
    private long queuedBytes;
    private volatile boolean closed;
    private long sent;
    private long potentiallyReceived;
    private long dropped;
    private long delivered;
    private long foreign;

    /**
     * Binds the port (with SO_REUSEADDR, so several radios or processes on one host can share it)
     * and starts the receiver thread.
     *
     * @throws UncheckedIOException when the socket cannot be opened or bound, naming address and port
     */
    public UdpRadio(UdpRadioConfig config) {
        this(config, ExperimentClock.wall());
    }

    /** The same, its waits on {@code clock}. */
    public UdpRadio(UdpRadioConfig config, ExperimentClock clock) {
        this.config = config;
        this.clock = clock;
        this.arrived = clock.newCondition(lock);
        this.target = new InetSocketAddress(config.broadcastAddress(), config.port());
        InetSocketAddress local = config.bindAddress() == null
                ? new InetSocketAddress(config.port())
                : new InetSocketAddress(config.bindAddress(), config.port());
        DatagramSocket s;
        try {
            s = BroadcastSockets.bind(local);
        } catch (IOException e) {
            throw new UncheckedIOException("UAV " + config.uavId() + ": cannot open UDP radio on " + local
                    + ": " + e.getMessage(), e);
        }
        this.socket = s;
        this.receiver = new Thread(this::receiveLoop, "udp-radio-" + config.uavId());
        receiver.setDaemon(true);
        receiver.start();
    }

    @Override
    public int uavId() {
        return config.uavId();
    }

    /** The local port actually bound. */
    public int localPort() {
        return socket.getLocalPort();
    }

    @Override
    public void send(byte[] payload) throws InterruptedException {
        Radio.checkPayload(config.uavId(), payload);
        if (closed) {
            throw new RadioClosedException("UAV " + config.uavId() + ": radio is closed");
        }
        byte[] data = UdpFrame.encode(config.uavId(), payload);
        try {
            socket.send(new DatagramPacket(data, data.length, target));
        } catch (IOException e) {
            if (closed) {
                throw new RadioClosedException("UAV " + config.uavId() + ": radio is closed");
            }
            throw new UncheckedIOException("UAV " + config.uavId() + ": UDP broadcast to " + target
                    + " failed: " + e.getMessage(), e);
        }
        lock.lock();
        try {
            sent++;
        } finally {
            lock.unlock();
        }
    }

    @Override
    public byte[] receive() throws InterruptedException {
        return take(Long.MAX_VALUE);
    }

    @Override
    public Optional<byte[]> receive(Duration timeout) throws InterruptedException {
        long nanos;
        try {
            nanos = Math.max(0, timeout.toNanos());
        } catch (ArithmeticException e) {
            nanos = Long.MAX_VALUE;
        }
        return Optional.ofNullable(take(nanos));
    }

    @Override
    public Optional<byte[]> poll() {
        lock.lock();
        try {
            return Optional.ofNullable(dequeue());
        } finally {
            lock.unlock();
        }
    }

    @Override
    public RadioStats stats() {
        lock.lock();
        try {
            return new RadioStats(sent, 0, 0, potentiallyReceived, 0, 0, 0, dropped, delivered, queue.size(), 0,
                    foreign);
        } finally {
            lock.unlock();
        }
    }

    /** Closes the socket and stops the receiver thread (waits for it). */
    @Override
    public void close() {
        closed = true;
        socket.close();
        lock.lock();
        try {
            arrived.signalAll();
        } finally {
            lock.unlock();
        }
        if (Thread.currentThread() != receiver) {
            boolean interrupted = false;
            while (receiver.isAlive()) {
                try {
                    receiver.join();
                } catch (InterruptedException e) {
                    interrupted = true;
                }
            }
            if (interrupted) {
                Thread.currentThread().interrupt();
            }
        }
    }

    private byte[] take(long timeoutNanos) throws InterruptedException {
        lock.lockInterruptibly();
        try {
            long deadline = timeoutNanos == Long.MAX_VALUE ? Long.MAX_VALUE
                    : ExperimentClock.saturatedAdd(clock.nanoTime(), timeoutNanos);
            while (true) {
                byte[] p = dequeue();
                if (p != null) {
                    return p;
                }
                if (closed) {
                    throw new RadioClosedException("UAV " + config.uavId() + ": radio is closed");
                }
                if (deadline != Long.MAX_VALUE && clock.nanoTime() >= deadline) {
                    return null;
                }
                arrived.awaitUntil(deadline);
            }
        } finally {
            lock.unlock();
        }
    }

    private byte[] dequeue() {
        byte[] p = queue.pollFirst();
        if (p != null) {
            queuedBytes -= p.length;
            delivered++;
        }
        return p;
    }

    private void receiveLoop() {
        byte[] buf = new byte[65_536];
        DatagramPacket packet = new DatagramPacket(buf, buf.length);
        while (!closed) {
            try {
                packet.setLength(buf.length);
                socket.receive(packet);
            } catch (SocketException e) {
                if (!closed) {
                    LOG.warn("UAV {}: UDP radio stopped receiving: {}", config.uavId(), e.getMessage());
                }
                return;
            } catch (IOException e) {
                LOG.warn("UAV {}: UDP receive failed: {}", config.uavId(), e.getMessage());
                continue;
            }
            int sender = UdpFrame.senderOf(packet.getData(), packet.getOffset(), packet.getLength());
            lock.lock();
            try {
                if (sender == UdpFrame.FOREIGN) {
                    foreign++;
                } else if (sender != config.uavId()) {
                    potentiallyReceived++;
                    int len = packet.getLength() - UdpFrame.HEADER_BYTES;
                    if (queuedBytes + len > config.bufferBytes()) {
                        dropped++;
                    } else {
                        int from = packet.getOffset() + UdpFrame.HEADER_BYTES;
                        queue.addLast(Arrays.copyOfRange(packet.getData(), from, from + len));
                        queuedBytes += len;
                        arrived.signalAll();
                    }
                }
            } finally {
                lock.unlock();
            }
        }
    }

    @Override
    public String toString() {
        return "UDP radio of UAV " + config.uavId() + " -> " + target;
    }
}
