package org.ardusim.radio;

import java.time.Duration;
import java.util.Optional;

/**
 * One UAV's broadcast radio, as protocol code sees it. The same interface is served by the
 * simulated medium ({@link SimulatedMedium#radio(int)}) and by UDP broadcast on a real UAV
 * ({@link UdpRadio}).
 *
 * <p>Payloads are copied on the way in and out: the caller may reuse its array after
 * {@link #send(byte[])} returns, and every receiver gets its own array.
 */
public interface Radio extends AutoCloseable {

    /** The largest payload one frame carries: a 1500 B Ethernet/WiFi MTU minus IPv4 (20) and UDP (8). */
    int MAX_PAYLOAD_BYTES = 1472;

    /** The UAV this radio belongs to (0-based). */
    int uavId();

    /**
     * Broadcasts {@code payload} to every UAV that can hear it. Blocks until the frame has started
     * on air: in simulation, after this UAV's previous frame has ended and, with carrier sensing,
     * after the medium is free (plus DIFS and backoff with DCF).
     *
     * @throws IllegalArgumentException when the payload is longer than {@link #MAX_PAYLOAD_BYTES}
     * @throws RadioClosedException when the radio is (or gets) closed
     * @throws InterruptedException when interrupted while waiting for the medium (nothing is sent)
     */
    void send(byte[] payload) throws InterruptedException;

    /** Waits until a frame is available and returns it. */
    byte[] receive() throws InterruptedException;

    /** Waits at most {@code timeout} for a frame; empty when none arrived in time. */
    Optional<byte[]> receive(Duration timeout) throws InterruptedException;

    /** Returns a frame that has already arrived, or empty, without waiting. */
    Optional<byte[]> poll();

    /** A consistent snapshot of this UAV's counters. */
    RadioStats stats();

    /** Releases this radio; blocked callers get {@link RadioClosedException}. Idempotent. */
    @Override
    void close();

    /** Checks the payload limit with a message that says what was wrong. */
    static void checkPayload(int uavId, byte[] payload) {
        if (payload == null) {
            throw new IllegalArgumentException("UAV " + uavId + ": payload must not be null");
        }
        if (payload.length > MAX_PAYLOAD_BYTES) {
            throw new IllegalArgumentException("UAV " + uavId + ": payload of " + payload.length
                    + " bytes refused, a frame carries at most " + MAX_PAYLOAD_BYTES + " bytes");
        }
    }
}
