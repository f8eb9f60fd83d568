package org.ardusim.experiment.remote;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetSocketAddress;
import java.net.SocketException;
import java.util.Arrays;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.BiConsumer;
import org.ardusim.radio.BroadcastSockets;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/** Opening the control port and stopping the threads that use it: what the companion and the UAV share. */
final class ControlSockets {
    private static final Logger LOG = LoggerFactory.getLogger(ControlSockets.class);
    /** Largest datagram read; anything longer is cut and then fails its MAC. */
    static final int RECEIVE_BUFFER_BYTES = 65_536;

    private ControlSockets() {
    }

    /**
     * Binds {@code config}'s port (SO_REUSEADDR, so a companion and UAVs on one host share it; broadcast on).
     *
     * @throws UncheckedIOException naming the address and port when it cannot
     */
    static DatagramSocket open(ControlConfig config, String who) {
        InetSocketAddress local = config.bindAddress() == null
                ? new InetSocketAddress(config.port())
                : new InetSocketAddress(config.bindAddress(), config.port());
        try {
            return BroadcastSockets.bind(local);
        } catch (IOException e) {
            throw new UncheckedIOException(who + ": cannot open the control channel on " + local.getHostString()
                    + ":" + config.port() + ": " + e.getMessage(), e);
        }
    }

    /**
     * Reads datagrams until {@code closed} (the socket closed under it): each one, copied, goes to
     * {@code handle}; a handler's RuntimeException drops that datagram (counted in {@code rejected}), never the
     * loop. {@code who} names the owner in the log ("companion", "UAV 3").
     */
    static void receiveLoop(DatagramSocket socket, AtomicBoolean closed, AtomicLong rejected, String who,
            BiConsumer<byte[], DatagramPacket> handle) {
        byte[] buf = new byte[RECEIVE_BUFFER_BYTES];
        DatagramPacket packet = new DatagramPacket(buf, buf.length);
        while (!closed.get()) {
            try {
                packet.setLength(buf.length);
                socket.receive(packet);
            } catch (SocketException e) {
                if (!closed.get()) {
                    LOG.warn("{}: control channel stopped receiving: {}", who, e.getMessage());
                }
                return;
            } catch (IOException e) {
                LOG.warn("{}: control channel receive failed: {}", who, e.getMessage());
                continue;
            }
            try {
                handle.accept(Arrays.copyOf(buf, packet.getLength()), packet);
            } catch (RuntimeException e) {
                rejected.incrementAndGet();
                LOG.warn("{}: control datagram from {} dropped", who, packet.getSocketAddress(), e);
            }
        }
    }

    /** Waits for each thread to end (unless it is the caller's), keeping the caller's interrupt flag. */
    static void join(Thread... threads) {
        boolean interrupted = false;
        for (Thread t : threads) {
            while (t != Thread.currentThread() && t.isAlive()) {
                try {
                    t.join();
                } catch (InterruptedException e) {
                    interrupted = true;
                }
            }
        }
        if (interrupted) {
            Thread.currentThread().interrupt();
        }
    }

    static Thread daemon(Runnable body, String name) {
        Thread t = new Thread(body, name);
        t.setDaemon(true);
        return t;
    }
}
