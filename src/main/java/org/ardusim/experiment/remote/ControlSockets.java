package org.ardusim.experiment.remote;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.DatagramSocket;
import java.net.InetSocketAddress;

/** Opening the control port and stopping the threads that use it: what the companion and the UAV share. */
final class ControlSockets {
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
        DatagramSocket s = null;
        try {
            s = new DatagramSocket(null);
            s.setReuseAddress(true);
            s.setBroadcast(true);
            s.bind(local);
            return s;
        } catch (IOException e) {
            if (s != null) {
                s.close();
            }
            throw new UncheckedIOException(who + ": cannot open the control channel on " + local.getHostString()
                    + ":" + config.port() + ": " + e.getMessage(), e);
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
