package org.ardusim.radio;

import java.net.InetAddress;

/**
 * How a real UAV's radio reaches the others over UDP broadcast.
 *
 * @param uavId this UAV's id, carried in every datagram so that its own broadcasts are recognised
 * @param broadcastAddress where frames are sent: the broadcast address of the WiFi subnet, e.g.
 *     192.168.1.255 for 192.168.1.0/24; there is deliberately no default
 * @param port UDP port every UAV listens and sends on (default 14650)
 * @param bindAddress local address to listen on; null for the wildcard address, which is what
 *     receiving broadcasts needs on Linux
 * @param bufferBytes bound of the reception queue in payload bytes
 */
public record UdpRadioConfig(int uavId, InetAddress broadcastAddress, int port, InetAddress bindAddress,
        int bufferBytes) {

    public static final int DEFAULT_PORT = 14650;

    public UdpRadioConfig {
        if (uavId < 0) {
            throw new IllegalArgumentException("UAV id must be >= 0, got " + uavId);
        }
        if (broadcastAddress == null) {
            throw new IllegalArgumentException("UDP radio: the broadcast address must be configured "
                    + "(there is no default); use the broadcast address of the UAVs' WiFi subnet, e.g. 192.168.1.255");
        }
        if (port < 1 || port > 65535) {
            throw new IllegalArgumentException("UDP radio: port must be in 1..65535, got " + port);
        }
        if (bufferBytes < Radio.MAX_PAYLOAD_BYTES) {
            throw new IllegalArgumentException("UDP radio: buffer of " + bufferBytes
                    + " bytes is smaller than one maximal frame (" + Radio.MAX_PAYLOAD_BYTES + " bytes)");
        }
    }

    /** Port 14650, wildcard bind, 163840 B buffer. */
    public static UdpRadioConfig of(int uavId, InetAddress broadcastAddress) {
        return new UdpRadioConfig(uavId, broadcastAddress, DEFAULT_PORT, null, RadioConfig.DEFAULT_BUFFER_BYTES);
    }

    public UdpRadioConfig withPort(int newPort) {
        return new UdpRadioConfig(uavId, broadcastAddress, newPort, bindAddress, bufferBytes);
    }

    public UdpRadioConfig withBindAddress(InetAddress address) {
        return new UdpRadioConfig(uavId, broadcastAddress, port, address, bufferBytes);
    }
}
