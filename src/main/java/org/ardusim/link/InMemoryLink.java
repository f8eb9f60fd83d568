package org.ardusim.link;

import java.nio.ByteBuffer;
import java.util.Arrays;

/**
 * One end of an in-memory connected pair, both ends on one loop (Netty's EmbeddedChannel in spirit): bytes
 * sent on one end arrive, as a task of the loop, at the other. With a {@link ManualLoop} a test decides
 * exactly when they arrive. {@link #cut()} and {@link #restore()} simulate a broken and a repaired cable.
 */
public final class InMemoryLink implements Link {
    private final EventLoop loop;
    private final String name;
    private InMemoryLink peer;
    private LinkHandler handler;
    private boolean opened;
    private volatile boolean connected;
    private volatile boolean closed;
    private volatile boolean cut;
    private volatile long dropped;

    private InMemoryLink(EventLoop loop, String name) {
        this.loop = loop;
        this.name = name;
    }

    /** A connected pair, ends named "a" and "b". */
    public static Pair pair(EventLoop loop) {
        InMemoryLink a = new InMemoryLink(loop, "a");
        InMemoryLink b = new InMemoryLink(loop, "b");
        a.peer = b;
        b.peer = a;
        return new Pair(a, b);
    }

    /** The two ends of a pair. */
    public record Pair(InMemoryLink a, InMemoryLink b) {
    }

    @Override
    public void open(LinkHandler h) {
        handler = h;
        loop.execute(() -> {
            opened = true;
            maybeConnect();
        });
    }

    private void maybeConnect() {
        if (opened && peer.opened && !closed && !peer.closed && !cut && !connected) {
            connected = true;
            peer.connected = true;
            handler.onConnected();
            peer.handler.onConnected();
        }
    }

    @Override
    public boolean send(byte[] data, int off, int len) {
        if (!connected) {
            dropped += len;
            return false;
        }
        byte[] copy = Arrays.copyOfRange(data, off, off + len);
        loop.execute(() -> {
            if (connected && peer.connected) {
                peer.handler.onBytes(ByteBuffer.wrap(copy));
            } else {
                dropped += copy.length;
            }
        });
        return true;
    }

    /** Breaks the cable: both ends see a disconnection, bytes in flight are lost. */
    public void cut() {
        loop.execute(() -> {
            cut = true;
            peer.cut = true;
            disconnectBoth("cable cut");
        });
    }

    /** Repairs the cable: both ends see a connection again. */
    public void restore() {
        loop.execute(() -> {
            cut = false;
            peer.cut = false;
            maybeConnect();
        });
    }

    private void disconnectBoth(String reason) {
        if (connected) {
            connected = false;
            peer.connected = false;
            if (!closed) {
                handler.onDisconnected(reason);
            }
            if (!peer.closed) {
                peer.handler.onDisconnected(reason);
            }
        }
    }

    @Override
    public EventLoop loop() {
        return loop;
    }

    @Override
    public boolean isConnected() {
        return connected;
    }

    @Override
    public long droppedBytes() {
        return dropped;
    }

    @Override
    public String describe() {
        return "memory:" + name;
    }

    @Override
    public void close() {
        loop.execute(() -> {
            if (closed) {
                return;
            }
            closed = true;
            disconnectBoth("closed by " + describe());
        });
    }
}
