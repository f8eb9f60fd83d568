package org.ardusim.radio;

import java.io.IOException;
import java.net.DatagramSocket;
import java.net.InetSocketAddress;

/** UDP sockets for broadcast on a shared port: the real UAV's radio and the companion's control channel. */
public final class BroadcastSockets {
    private BroadcastSockets() {
    }

    /**
     * A socket bound to {@code local} with SO_REUSEADDR (several radios, UAV processes or a companion on one host
     * share the port, and each gets every broadcast) and SO_BROADCAST on.
     *
     * @throws IOException when it cannot be bound (nothing is left open then)
     */
    public static DatagramSocket bind(InetSocketAddress local) throws IOException {
        DatagramSocket s = new DatagramSocket(null);
        try {
            s.setReuseAddress(true);
            s.setBroadcast(true);
            s.bind(local);
            return s;
        } catch (IOException | RuntimeException e) {
            s.close();
            throw e;
        }
    }
}
