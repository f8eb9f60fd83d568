package org.ardusim.experiment.remote;

import java.net.InetAddress;

/**
 * Where the control channel between the PC companion and the UAVs runs: UDP broadcast on its own port (the radio's
 * port carries only the protocol's datagrams).
 *
 * @param broadcast   the WiFi subnet's broadcast address (the same as the radio's); no default
 * @param port        the UDP port (default {@link #DEFAULT_PORT}), the same on the companion and every UAV
 * @param bindAddress local address to bind, null for the wildcard (what receiving broadcasts needs on Linux)
 * @param key         the shared key
 */
public record ControlConfig(InetAddress broadcast, int port, InetAddress bindAddress, ControlKey key) {
    public static final int DEFAULT_PORT = 14651;

    public ControlConfig {
        if (broadcast == null) {
            throw new IllegalArgumentException("control channel: the broadcast address must be configured "
                    + "(there is no default), e.g. 192.168.1.255");
        }
        if (port < 1 || port > 65_535) {
            throw new IllegalArgumentException("control port must be 1..65535, got " + port);
        }
        java.util.Objects.requireNonNull(key, "key");
    }

    /** Port 14651, wildcard bind, the given key. */
    public static ControlConfig of(InetAddress broadcast, ControlKey key) {
        return new ControlConfig(broadcast, DEFAULT_PORT, null, key);
    }

    public ControlConfig withPort(int p) {
        return new ControlConfig(broadcast, p, bindAddress, key);
    }
}
