package org.ardusim.vehicle.net;

import java.io.IOException;
import java.net.BindException;
import java.net.InetSocketAddress;
import java.net.StandardSocketOptions;
import java.nio.ByteBuffer;
import java.nio.channels.ClosedSelectorException;
import java.nio.channels.SelectionKey;
import java.nio.channels.Selector;
import java.nio.channels.ServerSocketChannel;
import java.nio.channels.SocketChannel;
import java.util.ArrayList;
import java.util.List;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The fleet's network side: one selector thread accepts GCS connections on every vehicle's port, reads their bytes,
 * parses MAVLink and hands decoded messages to the vehicle (which queues them for the physics thread). Writing is
 * done by the physics thread (see {@link Connection}). {@link #close()} stops the thread and closes every socket.
 */
public final class NetServer implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(NetServer.class);
    private final Selector selector;
    private final List<ServerSocketChannel> servers = new ArrayList<>();
    private final List<Connection> connections = new ArrayList<>();
    private final ByteBuffer readBuf = ByteBuffer.allocateDirect(64 * 1024);
    private Thread thread;
    private volatile boolean running;

    public NetServer() throws IOException {
        selector = Selector.open();
    }

    /**
     * Listens for one vehicle; returns the bound port (useful with port 0).
     * @throws IOException naming the address when the port is in use
     */
    public int listen(String host, int port, LinkListener listener) throws IOException {
        ServerSocketChannel s = ServerSocketChannel.open();
        try {
            s.setOption(StandardSocketOptions.SO_REUSEADDR, true);
            s.bind(new InetSocketAddress(host, port), 16);
            s.configureBlocking(false);
            s.register(selector, SelectionKey.OP_ACCEPT, listener);
        } catch (BindException e) {
            s.close();
            throw new IOException("cannot listen on " + host + ":" + port + ": port in use", e);
        } catch (IOException e) {
            s.close();
            throw new IOException("cannot listen on " + host + ":" + port + ": " + e.getMessage(), e);
        }
        servers.add(s);
        return ((InetSocketAddress) s.getLocalAddress()).getPort();
    }

    public void start() {
        running = true;
        thread = new Thread(this::loop, "ardusim-vehicle-net");
        thread.setDaemon(true);
        thread.start();
    }

    private void loop() {
        try {
            while (running) {
                selector.select(500);
                if (!running) {
                    break;
                }
                for (SelectionKey k : selector.selectedKeys()) {
                    try {
                        if (!k.isValid()) {
                            continue;
                        }
                        if (k.isAcceptable()) {
                            accept(k);
                        } else if (k.isReadable()) {
                            read(k);
                        }
                    } catch (IOException e) {
                        Object a = k.attachment();
                        if (a instanceof Connection) {
                            drop(k, (Connection) a);
                        }
                    }
                }
                selector.selectedKeys().clear();
            }
        } catch (ClosedSelectorException e) {
            // closing
        } catch (IOException | RuntimeException e) {
            if (running) {
                LOG.error("vehicle network loop failed", e);
            }
        }
    }

    private void accept(SelectionKey k) throws IOException {
        ServerSocketChannel s = (ServerSocketChannel) k.channel();
        LinkListener l = (LinkListener) k.attachment();
        SocketChannel ch = s.accept();
        if (ch == null) {
            return;
        }
        ch.configureBlocking(false);
        ch.setOption(StandardSocketOptions.TCP_NODELAY, true);
        Connection c = Connection.of(ch, l);
        ch.register(selector, SelectionKey.OP_READ, c);
        synchronized (connections) {
            connections.add(c);
        }
        l.connected(c);
    }

    private void read(SelectionKey k) throws IOException {
        Connection c = (Connection) k.attachment();
        SocketChannel ch = (SocketChannel) k.channel();
        for (int i = 0; i < 4; i++) {
            readBuf.clear();
            int n = ch.read(readBuf);
            if (n < 0) {
                drop(k, c);
                return;
            }
            if (n == 0) {
                return;
            }
            readBuf.flip();
            c.parser.feed(readBuf);
        }
    }

    private void drop(SelectionKey k, Connection c) {
        k.cancel();
        try {
            k.channel().close();
        } catch (IOException e) {
            // already gone
        }
        c.markClosed();
        synchronized (connections) {
            connections.remove(c);
        }
        ((LinkListener) c.owner()).disconnected(c);
    }

    /** Connections currently open (for statistics). */
    public int connectionCount() {
        synchronized (connections) {
            return connections.size();
        }
    }

    @Override
    public void close() {
        running = false;
        selector.wakeup();
        if (thread != null) {
            try {
                thread.join(5000);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
        for (SelectionKey k : selector.keys()) {
            try {
                k.channel().close();
            } catch (IOException e) {
                // closing anyway
            }
        }
        for (ServerSocketChannel s : servers) {
            try {
                s.close();
            } catch (IOException e) {
                // closing anyway
            }
        }
        synchronized (connections) {
            for (Connection c : connections) {
                c.markClosed();
                try {
                    c.channel().close();
                } catch (IOException e) {
                    // closing anyway
                }
            }
            connections.clear();
        }
        try {
            selector.close();
        } catch (IOException e) {
            // closing anyway
        }
    }
}
