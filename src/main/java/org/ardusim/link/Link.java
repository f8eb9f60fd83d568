package org.ardusim.link;

/**
 * A byte transport carrying MAVLink frames to one flight controller. Implementations: {@link TcpClientLink}
 * (SITL and the embedded fleet), {@link InMemoryLink} (tests), {@link SerialLink} (a Pixhawk on a companion
 * computer's serial port).
 *
 * <p>Threading: the handler is called on {@link #loop()}. {@link #send} may be called from any thread,
 * never blocks and copies the bytes; when the link is down or its outbound buffer is full the bytes are
 * dropped and counted (MAVLink's retries recover what matters).
 */
public interface Link extends AutoCloseable {
    /** Starts the transport (connecting, opening) and delivers its events to {@code handler}. Call once. */
    void open(LinkHandler handler);

    /** Queues {@code len} bytes for sending. Returns false when they were dropped (down, closed, full). */
    boolean send(byte[] data, int off, int len);

    /** The loop on which this link's handler runs and its state changes. */
    EventLoop loop();

    /** True while the transport is up. */
    boolean isConnected();

    /** Bytes dropped by {@link #send} so far. */
    long droppedBytes();

    /** A short human description: {@code tcp:127.0.0.1:5760}, {@code memory:a}. */
    String describe();

    /** Stops the transport for good; no handler call follows. Idempotent, callable from any thread. */
    @Override
    void close();
}
