package org.ardusim.link;

import java.util.PriorityQueue;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.TimeUnit;
import org.ardusim.time.ExperimentClock;
import org.ardusim.time.ManualClock;

/**
 * An event loop with a fake clock, driven by its user: nothing runs until {@link #runPending()} or
 * {@link #advanceMillis(long)} is called, and time moves only when told. Makes state-machine tests exact
 * (no sockets, no sleeps). {@link #inLoop()} is true on the thread that drives it. Its time is a
 * {@link ManualClock}, moved by {@link #advanceNanos}.
 */
public final class ManualLoop implements EventLoop {
    private final ConcurrentLinkedQueue<Runnable> tasks = new ConcurrentLinkedQueue<>();
    private final PriorityQueue<ScheduledTask> timers = new PriorityQueue<>();
    private final ManualClock clock = new ManualClock();
    private long now;
    private long order;
    private Thread driver;

    public ManualLoop() {
        driver = Thread.currentThread();
    }

    @Override
    public ExperimentClock clock() {
        return clock;
    }

    @Override
    public void execute(Runnable task) {
        tasks.add(task);
    }

    @Override
    public synchronized Cancellable schedule(Runnable task, long delayNanos) {
        ScheduledTask t = new ScheduledTask(now + Math.max(0, delayNanos), ++order, task);
        timers.add(t);
        return t;
    }

    @Override
    public synchronized long nanoTime() {
        return now;
    }

    @Override
    public boolean inLoop() {
        return Thread.currentThread() == driver;
    }

    /** Runs every queued task (and the ones they queue) and every timer already due. */
    public void runPending() {
        driver = Thread.currentThread();
        boolean progress = true;
        while (progress) {
            progress = false;
            Runnable r;
            while ((r = tasks.poll()) != null) {
                r.run();
                progress = true;
            }
            ScheduledTask t = dueTimer();
            if (t != null) {
                t.task.run();
                progress = true;
            }
        }
    }

    private synchronized ScheduledTask dueTimer() {
        ScheduledTask t;
        while ((t = timers.peek()) != null && (t.cancelled || t.deadlineNanos <= now)) {
            timers.poll();
            if (!t.cancelled) {
                return t;
            }
        }
        return null;
    }

    /** Moves the clock forward, firing timers in deadline order at their own instants. */
    public void advanceNanos(long nanos) {
        long target;
        synchronized (this) {
            target = now + nanos;
        }
        runPending();
        while (true) {
            ScheduledTask next;
            synchronized (this) {
                while ((next = timers.peek()) != null && next.cancelled) {
                    timers.poll();
                }
                if (next == null || next.deadlineNanos > target) {
                    now = target;
                    clock.advanceTo(now);
                    break;
                }
                now = next.deadlineNanos;
            }
            clock.advanceTo(now);
            runPending();
        }
        runPending();
    }

    public void advanceMillis(long millis) {
        advanceNanos(TimeUnit.MILLISECONDS.toNanos(millis));
    }

    /** Timers not yet fired nor cancelled. */
    public synchronized int pendingTimers() {
        int n = 0;
        for (ScheduledTask t : timers) {
            if (!t.cancelled) {
                n++;
            }
        }
        return n;
    }
}
