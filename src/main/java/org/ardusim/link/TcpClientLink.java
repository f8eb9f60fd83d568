package org.ardusim.link;

import java.io.IOException;
import java.net.InetSocketAddress;
import java.net.StandardSocketOptions;
import java.nio.ByteBuffer;
import java.nio.channels.SelectionKey;
import java.nio.channels.SocketChannel;
import java.util.concurrent.TimeUnit;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * A TCP client to a flight controller (SITL instance or embedded vehicle), served by a {@link NioLoop}.
 * It connects, and after a failure or a disconnection reconnects with a backoff (200 ms doubling to 2 s)
 * until closed, so a vehicle that comes back is found again. Writes go to a 64 KiB outbound buffer that
 * the loop drains; when it is full (a peer that stopped reading) new bytes are dropped and counted.
 *
 * <p>State ({@link State}) changes only on the loop.
 */
public final class TcpClientLink implements Link, NioLoop.Ready {
    private static final Logger LOG = LoggerFactory.getLogger(TcpClientLink.class);
    private static final long MIN_BACKOFF_NANOS = TimeUnit.MILLISECONDS.toNanos(200);
    private static final long MAX_BACKOFF_NANOS = TimeUnit.SECONDS.toNanos(2);
    private static final int OUT_CAPACITY = 64 * 1024;

    /** Connection states. */
    public enum State { NEW, CONNECTING, CONNECTED, BACKOFF, CLOSED }

    private final NioLoop loop;
    private final InetSocketAddress address;
    private final boolean reconnect;
    private final ByteBuffer out = ByteBuffer.allocate(OUT_CAPACITY);
    private LinkHandler handler;
    private SocketChannel channel;
    private SelectionKey key;
    private Cancellable retry;
    private long backoffNanos = MIN_BACKOFF_NANOS;
    private volatile State state = State.NEW;
    private volatile long dropped;
    private long connects;

    public TcpClientLink(NioLoop loop, InetSocketAddress address, boolean reconnect) {
        this.loop = loop;
        this.address = address;
        this.reconnect = reconnect;
    }

    /** A reconnecting link to {@code 127.0.0.1:port}. */
    public static TcpClientLink localhost(NioLoop loop, int port) {
        return new TcpClientLink(loop, new InetSocketAddress("127.0.0.1", port), true);
    }

    @Override
    public void open(LinkHandler h) {
        if (handler != null) {
            throw new IllegalStateException(describe() + " already opened");
        }
        handler = h;
        loop.execute(this::connect);
    }

    private void connect() {
        if (state == State.CLOSED) {
            return;
        }
        state = State.CONNECTING;
        try {
            channel = SocketChannel.open();
            channel.configureBlocking(false);
            channel.setOption(StandardSocketOptions.TCP_NODELAY, true);
            if (channel.connect(address)) {
                key = loop.register(channel, SelectionKey.OP_READ, this);
                connected();
            } else {
                key = loop.register(channel, SelectionKey.OP_CONNECT, this);
            }
        } catch (IOException e) {
            fail("connect failed: " + e.getMessage());
        }
    }

    private void connected() {
        state = State.CONNECTED;
        backoffNanos = MIN_BACKOFF_NANOS;
        connects++;
        out.clear();
        LOG.debug("{} connected", describe());
        try {
            handler.onConnected();
        } catch (RuntimeException e) {
            LOG.warn("{}: handler failed on connect", describe(), e);
        }
    }

    @Override
    public void onReady(SelectionKey k) {
        try {
            if (k.isConnectable()) {
                if (channel.finishConnect()) {
                    k.interestOps(SelectionKey.OP_READ);
                    connected();
                }
                return;
            }
            if (k.isValid() && k.isWritable()) {
                flush();
            }
            if (k.isValid() && k.isReadable()) {
                read();
            }
        } catch (IOException e) {
            fail(e.getMessage() == null ? e.toString() : e.getMessage());
        }
    }

    private void read() throws IOException {
        ByteBuffer buf = loop.readBuffer();
        for (int i = 0; i < 4 && state == State.CONNECTED; i++) {
            buf.clear();
            int n = channel.read(buf);
            if (n < 0) {
                fail("closed by peer");
                return;
            }
            if (n == 0) {
                return;
            }
            buf.flip();
            try {
                handler.onBytes(buf);
            } catch (RuntimeException e) {
                LOG.warn("{}: handler failed on bytes", describe(), e);
            }
            if (n < buf.capacity()) {
                return;
            }
        }
    }

    @Override
    public boolean send(byte[] data, int off, int len) {
        if (loop.inLoop()) {
            return enqueue(data, off, len);
        }
        if (state == State.CLOSED) {
            dropped += len;
            return false;
        }
        byte[] copy = java.util.Arrays.copyOfRange(data, off, off + len);
        loop.execute(() -> enqueue(copy, 0, copy.length));
        return true;
    }

    private boolean enqueue(byte[] data, int off, int len) {
        if (state != State.CONNECTED || out.remaining() < len) {
            dropped += len;
            return false;
        }
        out.put(data, off, len);
        try {
            flush();
        } catch (IOException e) {
            fail(e.getMessage() == null ? e.toString() : e.getMessage());
        }
        return true;
    }

    private void flush() throws IOException {
        out.flip();
        try {
            channel.write(out);
        } finally {
            out.compact();
        }
        if (key != null && key.isValid()) {
            key.interestOps(out.position() > 0 ? SelectionKey.OP_READ | SelectionKey.OP_WRITE : SelectionKey.OP_READ);
        }
    }

    private void fail(String reason) {
        boolean wasConnected = state == State.CONNECTED;
        closeChannel();
        if (state == State.CLOSED) {
            return;
        }
        state = reconnect ? State.BACKOFF : State.CLOSED;
        if (wasConnected) {
            LOG.debug("{} disconnected: {}", describe(), reason);
            try {
                handler.onDisconnected(reason);
            } catch (RuntimeException e) {
                LOG.warn("{}: handler failed on disconnect", describe(), e);
            }
        }
        if (reconnect && state == State.BACKOFF) {
            retry = loop.schedule(this::connect, backoffNanos);
            backoffNanos = Math.min(MAX_BACKOFF_NANOS, backoffNanos * 2);
        }
    }

    private void closeChannel() {
        if (key != null) {
            key.cancel();
            key = null;
        }
        if (channel != null) {
            try {
                channel.close();
            } catch (IOException e) {
                LOG.debug("close", e);
            }
            channel = null;
        }
        out.clear();
    }

    @Override
    public EventLoop loop() {
        return loop;
    }

    @Override
    public boolean isConnected() {
        return state == State.CONNECTED;
    }

    public State state() {
        return state;
    }

    /** Successful connections so far (1 + reconnections); loop-confined, read it on the loop or after close. */
    public long connectCount() {
        return connects;
    }

    @Override
    public long droppedBytes() {
        return dropped;
    }

    @Override
    public String describe() {
        return "tcp:" + address.getHostString() + ":" + address.getPort();
    }

    @Override
    public void close() {
        Runnable r = () -> {
            state = State.CLOSED;
            if (retry != null) {
                retry.cancel();
            }
            closeChannel();
        };
        if (loop.inLoop() || loop.isTerminated()) {
            r.run();
        } else {
            state = State.CLOSED;
            loop.execute(r);
        }
    }
}
