package org.ardusim.experiment.remote;

import java.time.Duration;
import java.util.Collections;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.concurrent.locks.Condition;
import java.util.concurrent.locks.ReentrantLock;

/**
 * The {@link CommandTicket} of {@link CompanionStation}: the datagram it resends, and the acknowledgements its
 * receive thread records. It ends (no more resends, no more acknowledgements) when complete, when its resend window
 * and grace are over, or when the station closes; {@link #awaitComplete} returns then too.
 */
final class Ticket implements CommandTicket {
    private final ControlCommand command;
    private final long seq;
    private final long session;
    private final Set<Integer> targets;
    private final byte[] datagram;
    private final long resendUntilNanos;
    private final long endNanos;
    private final ReentrantLock lock = new ReentrantLock();
    private final Condition changed = lock.newCondition();
    private final Map<Integer, String> acknowledged = new TreeMap<>(); // guarded by lock
    private boolean ended; // guarded by lock
    /** When it is next resent: the station's resend thread's, under the station's lock. */
    long nextResendNanos;
    /** Whether a failed transmission was logged already. */
    volatile boolean sendFailureLogged;

    Ticket(ControlCommand command, long session, long seq, Set<Integer> targets, byte[] datagram, long sentNanos,
            long resendWindowNanos, long graceNanos, long resendIntervalNanos) {
        this.command = command;
        this.session = session;
        this.seq = seq;
        this.targets = Collections.unmodifiableSet(new TreeSet<>(targets));
        this.datagram = datagram;
        this.resendUntilNanos = sentNanos + resendWindowNanos;
        this.endNanos = resendUntilNanos + graceNanos;
        this.nextResendNanos = sentNanos + resendIntervalNanos;
    }

    @Override
    public ControlCommand command() {
        return command;
    }

    @Override
    public long seq() {
        return seq;
    }

    @Override
    public Set<Integer> targets() {
        return targets;
    }

    /**
     * {@inheritDoc} The text is the UAV's for this command, or, when the UAV's status already names a later
     * command of the session (which makes this one stale to it), "superseded by seq N: " and that one's text.
     */
    @Override
    public Map<Integer, String> acknowledged() {
        lock.lock();
        try {
            return Collections.unmodifiableMap(new TreeMap<>(acknowledged));
        } finally {
            lock.unlock();
        }
    }

    @Override
    public boolean complete() {
        lock.lock();
        try {
            return acknowledged.size() == targets.size();
        } finally {
            lock.unlock();
        }
    }

    /** {@inheritDoc} Returns early, false, when the ticket ended incomplete (window over, station closed). */
    @Override
    public boolean awaitComplete(Duration timeout) throws InterruptedException {
        long left = timeout.isNegative() ? 0 : saturatedNanos(timeout);
        lock.lockInterruptibly();
        try {
            while (acknowledged.size() < targets.size() && !ended && left > 0) {
                left = changed.awaitNanos(left);
            }
            return acknowledged.size() == targets.size();
        } finally {
            lock.unlock();
        }
    }

    /** Records the acknowledgement {@code s} carries, if it is one of this ticket's. */
    void onStatus(UavStatus s) {
        if (!targets.contains(s.uavId()) || s.ackSession() != session || s.ackSeq() < seq) {
            return;
        }
        lock.lock();
        try {
            if (ended || acknowledged.containsKey(s.uavId())) {
                return;
            }
            acknowledged.put(s.uavId(),
                    s.ackSeq() == seq ? s.ackText() : "superseded by seq " + s.ackSeq() + ": " + s.ackText());
            changed.signalAll();
        } finally {
            lock.unlock();
        }
    }

    /** Stops taking acknowledgements and wakes the waiters. */
    void end() {
        lock.lock();
        try {
            ended = true;
            changed.signalAll();
        } finally {
            lock.unlock();
        }
    }

    byte[] datagram() {
        return datagram;
    }

    boolean resending(long nowNanos) {
        return nowNanos - resendUntilNanos < 0;
    }

    boolean over(long nowNanos) {
        return nowNanos - endNanos >= 0;
    }

    long endNanos() {
        return endNanos;
    }

    /** The targets that did not acknowledge yet. */
    Set<Integer> missing() {
        lock.lock();
        try {
            Set<Integer> m = new TreeSet<>(targets);
            m.removeAll(acknowledged.keySet());
            return m;
        } finally {
            lock.unlock();
        }
    }

    private static long saturatedNanos(Duration d) {
        try {
            return d.toNanos();
        } catch (ArithmeticException e) {
            return Long.MAX_VALUE;
        }
    }

    @Override
    public String toString() {
        return command + " seq " + seq + " to " + targets;
    }
}
