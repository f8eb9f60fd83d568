package org.ardusim.vehicle.net;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.SocketChannel;
import java.nio.channels.WritableByteChannel;
import org.ardusim.mavlink.MavlinkEncoder;
import org.ardusim.mavlink.MavlinkFrame;
import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MavlinkParser;

/**
 * One GCS connection to one vehicle. The selector thread owns the parser and the reading side; the physics thread
 * owns the encoder and the bounded outgoing buffer, which it writes with non-blocking writes at the end of each
 * step (a frame that does not fit in the buffer is dropped and counted: a slow client loses its newest telemetry,
 * never stalls the loop). The peer's MAVLink version is followed: a MAVLink 1 peer is answered in MAVLink 1.
 *
 * <p>The bytes go to a {@link WritableByteChannel}: a non-blocking {@link SocketChannel} for a TCP client
 * ({@link NetServer}), or the vehicle's end of an in-process connection ({@link LocalServer}), which accepts at most
 * what fits in its bounded in-flight window, as a socket's send buffer does.
 */
public final class Connection {
    /** Outgoing buffer per connection: about 2 s of full-rate telemetry. */
    public static final int OUT_CAPACITY = 64 * 1024;

    private final WritableByteChannel channel;
    private final Object owner;
    final MavlinkParser parser;
    private final ByteBuffer out = ByteBuffer.allocate(OUT_CAPACITY);
    private final MavlinkEncoder encoder;
    private final byte[] frame = new byte[MavlinkFrame.MAX_FRAME_LENGTH];
    private volatile boolean peerV1;
    private volatile boolean closed;
    private long droppedFrames;
    private long sentFrames;
    /** Next parameter index of a PARAM_REQUEST_LIST in progress on this link, or -1 (physics thread). */
    public int paramCursor = -1;

    Connection(WritableByteChannel channel, Object owner, int sysId, int compId, MavlinkParser parserOrNull,
               java.util.function.Function<Connection, MavlinkParser> parserFactory) {
        this.channel = channel;
        this.owner = owner;
        this.encoder = new MavlinkEncoder(sysId, compId);
        this.parser = parserOrNull != null ? parserOrNull : parserFactory.apply(this);
    }

    /** The vehicle (or other owner) this connection belongs to. */
    public Object owner() {
        return owner;
    }

    private volatile int peerSys;
    private volatile int peerComp;

    /** System and component id of the peer's last frame (replies are addressed to it). */
    public int peerSys() {
        return peerSys;
    }

    public int peerComp() {
        return peerComp;
    }

    void markPeer(int sys, int comp) {
        if (sys != peerSys) {
            peerSys = sys;
        }
        if (comp != peerComp) {
            peerComp = comp;
        }
    }

    void markPeerVersion(int version) {
        if ((version == 1) != peerV1) {
            peerV1 = version == 1;
        }
    }

    public boolean peerV1() {
        return peerV1;
    }

    /** Encodes one message into the outgoing buffer; false (and counted) when it does not fit or the link is closed. */
    public boolean send(MavlinkMessage m) {
        if (closed) {
            return false;
        }
        boolean v1 = peerV1 && m.def().id() <= 255;
        int n = encoder.encode(m, v1, frame, 0);
        if (out.remaining() < n) {
            droppedFrames++;
            return false;
        }
        out.put(frame, 0, n);
        sentFrames++;
        return true;
    }

    /** Free space in the outgoing buffer (bytes). */
    public int free() {
        return out.remaining();
    }

    /** Writes what the socket accepts now, without blocking; keeps the rest for the next step. */
    public void flush() {
        if (out.position() == 0 || closed) {
            return;
        }
        out.flip();
        try {
            channel.write(out);
        } catch (IOException e) {
            closed = true;
        }
        out.compact();
    }

    public boolean closed() {
        return closed;
    }

    void markClosed() {
        closed = true;
    }

    public long droppedFrames() {
        return droppedFrames;
    }

    public long sentFrames() {
        return sentFrames;
    }

    WritableByteChannel channel() {
        return channel;
    }

    /**
     * A connection of {@code listener}'s vehicle writing to {@code channel}, with the parser every GCS link uses:
     * it follows the peer's MAVLink version and ids and hands the messages the vehicle wants to
     * {@link LinkListener#received}, on the thread that feeds it.
     */
    static Connection of(WritableByteChannel channel, LinkListener listener) {
        return new Connection(channel, listener, listener.sysId(), 1, null, conn -> new MavlinkParser(frame -> {
            conn.markPeerVersion(frame.version());
            conn.markPeer(frame.sysId(), frame.compId());
            if (listener.wants(frame.msgId())) {
                listener.received(conn, frame.decode());
            }
        }));
    }

    @Override
    public String toString() {
        String peer;
        if (channel instanceof SocketChannel socket) {
            try {
                peer = String.valueOf(socket.getRemoteAddress());
            } catch (IOException | RuntimeException e) {
                peer = "?";
            }
        } else {
            peer = String.valueOf(channel);
        }
        return "link " + peer;
    }
}
