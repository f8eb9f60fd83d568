package org.ardusim.experiment.remote;

import java.net.InetAddress;

/**
 * A UAV the companion hears: its last status and when and from where it came.
 *
 * @param status        the last status beacon
 * @param lastSeenNanos {@link System#nanoTime()} when it arrived
 * @param from          the sender's address
 */
public record HeardUav(UavStatus status, long lastSeenNanos, InetAddress from) {
    /** Seconds since its last status, at {@code nowNanos} ({@link System#nanoTime()}). */
    public double secondsSinceSeen(long nowNanos) {
        return (nowNanos - lastSeenNanos) / 1e9;
    }
}
