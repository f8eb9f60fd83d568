package org.ardusim.link;

/** A timer entry of a loop: ordered by deadline, then by submission. */
final class ScheduledTask implements Cancellable, Comparable<ScheduledTask> {
    final long deadlineNanos;
    final long order;
    final Runnable task;
    volatile boolean cancelled;

    ScheduledTask(long deadlineNanos, long order, Runnable task) {
        this.deadlineNanos = deadlineNanos;
        this.order = order;
        this.task = task;
    }

    @Override
    public void cancel() {
        cancelled = true;
    }

    @Override
    public int compareTo(ScheduledTask o) {
        int c = Long.compare(deadlineNanos, o.deadlineNanos);
        return c != 0 ? c : Long.compare(order, o.order);
    }
}
