package org.ardusim.cli;

import java.io.IOException;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.util.concurrent.ThreadLocalRandom;

/**
 * A TCP port held busy by a real listening socket, in the cli tests' own range (33000–35999, so that other
 * people's runs on 5760 and this test never meet), with the {@code blocks} blocks of ten ports after it free when
 * it is taken: where a run configured on it will move.
 */
final class HeldPort implements AutoCloseable {
    private final ServerSocket socket;

    private HeldPort(ServerSocket socket) {
        this.socket = socket;
    }

    /** Holds a port P (a multiple of ten) whose next {@code blocks}·10 ports are free now. */
    static HeldPort withFreeBlocksAfter(int blocks) throws IOException {
        InetAddress lo = InetAddress.getLoopbackAddress();
        for (int attempt = 0; attempt < 200; attempt++) {
            int p = 33000 + 10 * ThreadLocalRandom.current().nextInt(0, 290 - blocks);
            if (!freeAfter(p, blocks)) {
                continue;
            }
            try {
                return new HeldPort(new ServerSocket(p, 1, lo));
            } catch (IOException busy) {
                // someone else has it: another one
            }
        }
        throw new IOException("no free port with " + blocks + " free blocks after it in 33000..35999");
    }

    private static boolean freeAfter(int p, int blocks) {
        for (int q = p + 1; q <= p + 10 * blocks + 5; q++) {
            try (ServerSocket s = new ServerSocket(q, 1, InetAddress.getLoopbackAddress())) {
                s.getLocalPort();
            } catch (IOException e) {
                return false;
            }
        }
        return true;
    }

    int port() {
        return socket.getLocalPort();
    }

    @Override
    public void close() throws IOException {
        socket.close();
    }
}
