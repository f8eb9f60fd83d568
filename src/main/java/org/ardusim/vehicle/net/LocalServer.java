package org.ardusim.vehicle.net;

import java.nio.ByteBuffer;
import java.nio.channels.ClosedChannelException;
import java.nio.channels.WritableByteChannel;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.concurrent.Executor;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.Consumer;

/**
 * The fleet's in-process side: GCS connections to vehicles in this JVM with no socket, no port and no thread of
 * their own, so that they can run on any experiment clock (virtual time). A connection is what a TCP client of
 * {@link NetServer} is to the vehicle: the GCS's bytes are parsed with the same parser, on the thread that writes
 * them, and posted into the vehicle's inbox; the vehicle sees it connect and close. The vehicle's bytes (written by
 * the physics thread in {@link Connection#flush()}) are copied and handed to the GCS as tasks of its executor (its
 * link's loop); at most {@link #IN_FLIGHT_LIMIT} bytes may wait there, as in a socket's send buffer, and beyond
 * that they stay in the connection's bounded buffer, where the newest frames are dropped and counted: the physics
 * thread never blocks.
 *
 * <p>Thread-safe. {@link #close()} closes every connection: each vehicle sees it close and each GCS is told, on
 * its executor.
 */
public final class LocalServer implements AutoCloseable {
    /** Vehicle bytes handed to a GCS's executor and not yet delivered, per connection (as much as it buffers). */
    public static final int IN_FLIGHT_LIMIT = Connection.OUT_CAPACITY;

    private final List<Pipe> pipes = new ArrayList<>();   // guarded by itself
    private volatile boolean closed;

    /**
     * Connects a GCS to {@code listener}'s vehicle. The vehicle's bytes go to {@code toGcs}, and the end of the
     * connection from the vehicle's side (the server closing) to {@code closedByVehicle}, both as tasks of
     * {@code executor}. Returns the GCS's end: writing to it sends bytes to the vehicle (never blocks; any thread,
     * serialised), closing it closes the connection (no call to {@code closedByVehicle} follows).
     *
     * @throws IllegalStateException when the server is closed
     */
    public WritableByteChannel connect(LinkListener listener, Executor executor, Consumer<ByteBuffer> toGcs,
                                       Consumer<String> closedByVehicle) {
        Objects.requireNonNull(listener, "listener");
        Pipe p = new Pipe(listener, Objects.requireNonNull(executor, "executor"), Objects.requireNonNull(toGcs,
                "toGcs"), Objects.requireNonNull(closedByVehicle, "closedByVehicle"));
        synchronized (pipes) {
            if (closed) {
                throw new IllegalStateException("the fleet is closed");
            }
            pipes.add(p);
        }
        listener.connected(p.connection);
        return p.gcsEnd;
    }

    /** In-process connections open now. */
    public int connectionCount() {
        synchronized (pipes) {
            return pipes.size();
        }
    }

    /** Closes every connection: the vehicles see them close, the GCSs are told. Idempotent. */
    @Override
    public void close() {
        List<Pipe> all;
        synchronized (pipes) {
            closed = true;
            all = new ArrayList<>(pipes);
            pipes.clear();
        }
        for (Pipe p : all) {
            p.close("fleet closed", true);
        }
    }

    private void remove(Pipe p) {
        synchronized (pipes) {
            pipes.remove(p);
        }
    }

    /** One in-process connection: the vehicle's end (a channel the connection writes to) and the GCS's end. */
    private final class Pipe {
        final LinkListener listener;
        final Executor executor;
        final Consumer<ByteBuffer> toGcs;
        final Consumer<String> closedByVehicle;
        final AtomicInteger inFlight = new AtomicInteger();
        final Connection connection;
        final WritableByteChannel gcsEnd = new GcsEnd();
        private boolean ended;   // guarded by this

        Pipe(LinkListener listener, Executor executor, Consumer<ByteBuffer> toGcs, Consumer<String> closedByVehicle) {
            this.listener = listener;
            this.executor = executor;
            this.toGcs = toGcs;
            this.closedByVehicle = closedByVehicle;
            this.connection = Connection.of(new VehicleEnd(), listener);
        }

        /** Ends the connection once: the vehicle sees it closed; the GCS is told when the vehicle's side ends it. */
        void close(String reason, boolean tellGcs) {
            synchronized (this) {
                if (ended) {
                    return;
                }
                ended = true;
            }
            remove(this);
            connection.markClosed();
            listener.disconnected(connection);
            if (tellGcs) {
                executor.execute(() -> closedByVehicle.accept(reason));
            }
        }

        synchronized boolean ended() {
            return ended;
        }

        /** What {@link Connection#flush()} writes to (physics thread): copies and posts, within the window. */
        private final class VehicleEnd implements WritableByteChannel {
            @Override
            public int write(ByteBuffer src) throws ClosedChannelException {
                if (ended()) {
                    throw new ClosedChannelException();
                }
                int n = Math.min(src.remaining(), IN_FLIGHT_LIMIT - inFlight.get());
                if (n <= 0) {
                    return 0;   // the GCS has not taken what it was given: the rest waits in the connection
                }
                byte[] copy = new byte[n];
                src.get(copy);
                inFlight.addAndGet(n);
                executor.execute(() -> {
                    inFlight.addAndGet(-n);
                    toGcs.accept(ByteBuffer.wrap(copy));
                });
                return n;
            }

            @Override
            public boolean isOpen() {
                return !ended();
            }

            @Override
            public void close() {
                Pipe.this.close("closed by the vehicle", true);
            }

            @Override
            public String toString() {
                return "in-process";
            }
        }

        /** The GCS's end: writes parse on the writer's thread and post into the vehicle's inbox. */
        private final class GcsEnd implements WritableByteChannel {
            @Override
            public int write(ByteBuffer src) throws ClosedChannelException {
                synchronized (this) {   // one parser: writers from several threads take turns
                    if (ended()) {
                        throw new ClosedChannelException();
                    }
                    int n = src.remaining();
                    connection.parser.feed(src);
                    return n;
                }
            }

            @Override
            public boolean isOpen() {
                return !ended();
            }

            @Override
            public void close() {
                Pipe.this.close("closed by the GCS", false);
            }

            @Override
            public String toString() {
                return "in-process GCS end of vehicle " + listener.sysId();
            }
        }
    }
}
