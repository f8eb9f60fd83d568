package org.ardusim.cli;

import java.io.Closeable;
import java.io.IOException;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.util.concurrent.ThreadLocalRandom;

/**
 * A port held busy by a real socket, in the cli tests' own range (33000–35999, so that other people's runs on
 * 5760 and these tests never meet): a base B (a multiple of ten) whose block and the blocks after it were free
 * when it was chosen, with one port of its first block taken — where a run configured on B must move from.
 */
final class HeldPort implements AutoCloseable {
    private final int base;
    private final int held;
    private final Closeable socket;

    private HeldPort(int base, int held, Closeable socket) {
        this.base = base;
        this.held = held;
        this.socket = socket;
    }

    /** TCP port B itself held, with {@code blocks}·10 free ports after it. */
    static HeldPort withFreeBlocksAfter(int blocks) throws IOException {
        return hold(0, false, blocks);
    }

    /** UDP port B + {@code offset} held, with B and {@code blocks}·10 ports after it otherwise free. */
    static HeldPort udp(int offset, int blocks) throws IOException {
        return hold(offset, true, blocks);
    }

    private static HeldPort hold(int offset, boolean udp, int blocks) throws IOException {
        InetAddress lo = InetAddress.getLoopbackAddress();
        for (int attempt = 0; attempt < 200; attempt++) {
            int b = 33000 + 10 * ThreadLocalRandom.current().nextInt(0, 290 - blocks);
            if (!free(b, b + 10 * blocks + 9)) {
                continue;
            }
            try {
                Closeable s = udp ? new DatagramSocket(new InetSocketAddress(lo, b + offset))
                        : new ServerSocket(b + offset, 1, lo);
                return new HeldPort(b, b + offset, s);
            } catch (IOException busy) {
                // someone took it meanwhile: another one
            }
        }
        throw new IOException("no free run of ports in 33000..35999");
    }

    private static boolean free(int from, int to) {
        InetAddress lo = InetAddress.getLoopbackAddress();
        for (int q = from; q <= to; q++) {
            try (ServerSocket t = new ServerSocket(q, 1, lo);
                 DatagramSocket u = new DatagramSocket(new InetSocketAddress(lo, q))) {
                t.getLocalPort();
                u.getLocalPort();
            } catch (IOException e) {
                return false;
            }
        }
        return true;
    }

    /** The base B. */
    int port() {
        return base;
    }

    /** The port held busy. */
    int held() {
        return held;
    }

    @Override
    public void close() throws IOException {
        socket.close();
    }
}
