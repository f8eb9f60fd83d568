package org.ardusim.link;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.WritableByteChannel;
import java.util.Objects;
import java.util.concurrent.Executor;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.Consumer;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * A link to a flight controller in this JVM, with no socket and no thread: the Controller's side of an embedded
 * vehicle of an in-process fleet, so that both can run on any experiment clock (with a {@link ClockLoop}, virtual
 * time). It knows the other side only as a {@link Connector} of plain JDK types (the link layer does not see the
 * vehicles): for the embedded fleet, {@code (ex, toGcs, closed) -> fleet.connect(i, ex, toGcs, closed)}.
 *
 * <p>{@link #open} connects on the loop, then calls {@link LinkHandler#onConnected}; the vehicle's bytes arrive as
 * tasks of the loop, after it. {@link #send} writes to the other side on the caller's thread (the vehicle parses
 * there and only queues the messages), never blocks; before the link is up and after it went down the bytes are
 * dropped and counted. When the other side ends the connection (the fleet closes) the handler gets
 * {@link LinkHandler#onDisconnected}; there is no reconnection. {@link #close} ends the connection (the vehicle sees
 * it close) and, as for every link, no handler call follows.
 */
public final class InProcessLink implements Link {
    private static final Logger LOG = LoggerFactory.getLogger(InProcessLink.class);

    /** Opens the other side of an in-process connection. */
    @FunctionalInterface
    public interface Connector {
        /**
         * Connects; the other side's bytes go to {@code toGcs}, and its end of the connection to
         * {@code closedByPeer}, both as tasks of {@code executor}. Returns the channel to write to it; closing it
         * ends the connection.
         */
        WritableByteChannel connect(Executor executor, Consumer<ByteBuffer> toGcs, Consumer<String> closedByPeer);
    }

    private final EventLoop loop;
    private final String name;
    private final Connector connector;
    private final AtomicLong dropped = new AtomicLong();
    private LinkHandler handler;   // set by open, read on the loop
    private volatile WritableByteChannel peer;
    private volatile boolean connected;
    private volatile boolean closed;
    private boolean opened;

    /** A link on {@code loop}, described as {@code inproc:name}, to what {@code connector} opens. */
    public InProcessLink(EventLoop loop, String name, Connector connector) {
        this.loop = Objects.requireNonNull(loop, "loop");
        this.name = Objects.requireNonNull(name, "name");
        this.connector = Objects.requireNonNull(connector, "connector");
    }

    @Override
    public void open(LinkHandler h) {
        synchronized (this) {
            if (opened) {
                throw new IllegalStateException(describe() + " is already open");
            }
            opened = true;
            handler = Objects.requireNonNull(h, "handler");
        }
        loop.execute(this::connect);
    }

    private void connect() {
        if (closed) {
            return;
        }
        WritableByteChannel ch;
        try {
            ch = connector.connect(loop, this::received, this::closedByPeer);
        } catch (RuntimeException e) {
            LOG.warn("{}: cannot connect: {}", describe(), e.toString());
            return;
        }
        peer = ch;
        if (closed) {   // closed while connecting
            closeQuietly(ch);
            return;
        }
        connected = true;
        try {
            handler.onConnected();
        } catch (RuntimeException e) {
            LOG.warn("{}: handler failed on connect", describe(), e);
        }
    }

    /** On the loop: bytes of the other side. */
    private void received(ByteBuffer data) {
        if (!connected || closed) {
            return;
        }
        try {
            handler.onBytes(data);
        } catch (RuntimeException e) {
            LOG.warn("{}: handler failed on bytes", describe(), e);
        }
    }

    /** On the loop: the other side ended the connection. */
    private void closedByPeer(String reason) {
        boolean was = connected;
        connected = false;
        if (was && !closed) {
            try {
                handler.onDisconnected(reason);
            } catch (RuntimeException e) {
                LOG.warn("{}: handler failed on disconnect", describe(), e);
            }
        }
    }

    @Override
    public boolean send(byte[] data, int off, int len) {
        Objects.checkFromIndexSize(off, len, data.length);
        WritableByteChannel ch = peer;
        if (!connected || closed || ch == null) {
            dropped.addAndGet(len);
            return false;
        }
        try {
            ch.write(ByteBuffer.wrap(data, off, len));
            return true;
        } catch (IOException e) {
            dropped.addAndGet(len);   // the other side closed in the meantime
            return false;
        }
    }

    @Override
    public EventLoop loop() {
        return loop;
    }

    @Override
    public boolean isConnected() {
        return connected && !closed;
    }

    @Override
    public long droppedBytes() {
        return dropped.get();
    }

    @Override
    public String describe() {
        return "inproc:" + name;
    }

    @Override
    public void close() {
        if (closed) {
            return;
        }
        closed = true;
        connected = false;
        WritableByteChannel ch = peer;
        if (ch != null) {
            closeQuietly(ch);
        }
    }

    private void closeQuietly(WritableByteChannel ch) {
        try {
            ch.close();
        } catch (IOException e) {
            LOG.debug("{}: close", describe(), e);
        }
    }
}
