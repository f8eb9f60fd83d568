package org.ardusim.link;

import java.util.ArrayDeque;
import java.util.Objects;
import java.util.PriorityQueue;
import java.util.concurrent.locks.ReentrantLock;
import org.ardusim.time.ClockCondition;
import org.ardusim.time.ExperimentClock;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * An event loop without I/O whose one thread is an experiment thread of its clock: for links that need no selector
 * (in-process links to the embedded fleet, {@link InProcessLink}) and so can run on any {@link ExperimentClock},
 * including one that does not follow the wall (a {@link org.ardusim.time.ManualClock}, virtual time). The thread is
 * made with {@link ExperimentClock#newThread} and waits only through a {@link ClockCondition} of its own lock:
 * until the next timer's deadline, or until signalled when there is none; {@link #execute} and {@link #schedule}
 * signal it from any thread. That is what lets a clock that jumps to the next event see the loop as waiting.
 *
 * <p>Tasks run in submission order; timers ({@link #schedule}, the delay from the clock's {@link #nanoTime()}) by
 * deadline, then by submission; a cancelled timer is skipped when its deadline comes. Each round runs the tasks
 * queued when it began, then the timers due at that instant. A task that throws is logged and the loop goes on.
 *
 * <p>Owner: whoever creates it closes it ({@link #close()} stops the thread; tasks submitted afterwards are
 * dropped).
 */
public final class ClockLoop implements EventLoop, AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(ClockLoop.class);
    /** Wall time {@link #close()} waits for the thread to end. */
    private static final long JOIN_MILLIS = 5000;

    private final ExperimentClock clock;
    private final Thread thread;
    private final ReentrantLock lock = new ReentrantLock();
    private final ClockCondition wake;
    private ArrayDeque<Runnable> tasks = new ArrayDeque<>();   // guarded by lock
    private ArrayDeque<Runnable> running = new ArrayDeque<>();   // loop thread only
    private final PriorityQueue<ScheduledTask> timers = new PriorityQueue<>();   // guarded by lock
    private long order;   // guarded by lock
    private volatile boolean open = true;

    /** A loop whose thread, named {@code name}, is an experiment thread of {@code clock}; started at once. */
    public ClockLoop(String name, ExperimentClock clock) {
        this.clock = Objects.requireNonNull(clock, "clock");
        this.wake = clock.newCondition(lock);
        this.thread = clock.newThread(name, this::run);
        thread.setDaemon(true);
        thread.start();
    }

    @Override
    public void execute(Runnable task) {
        Objects.requireNonNull(task, "task");
        lock.lock();
        try {
            if (!open) {
                return;
            }
            boolean first = tasks.isEmpty();   // otherwise the loop was signalled and has not taken them yet
            tasks.add(task);
            if (first && !inLoop()) {
                wake.signal();
            }
        } finally {
            lock.unlock();
        }
    }

    @Override
    public Cancellable schedule(Runnable task, long delayNanos) {
        Objects.requireNonNull(task, "task");
        lock.lock();
        try {
            ScheduledTask t = new ScheduledTask(ExperimentClock.saturatedAdd(clock.nanoTime(), Math.max(0, delayNanos)),
                    ++order, task);
            if (open) {
                timers.add(t);
                if (!inLoop() && timers.peek() == t) {
                    wake.signal();   // an earlier deadline than the one the loop waits for
                }
            }
            return t;
        } finally {
            lock.unlock();
        }
    }

    @Override
    public long nanoTime() {
        return clock.nanoTime();
    }

    @Override
    public ExperimentClock clock() {
        return clock;
    }

    @Override
    public boolean inLoop() {
        return Thread.currentThread() == thread;
    }

    /** The loop's thread name (for logs and the threads table). */
    public String threadName() {
        return thread.getName();
    }

    private void run() {
        try {
            while (true) {
                ArrayDeque<Runnable> batch;
                lock.lock();
                try {
                    while (open && tasks.isEmpty() && !timerDue()) {
                        ScheduledTask next = timers.peek();
                        wake.awaitUntil(next == null ? Long.MAX_VALUE : next.deadlineNanos);
                    }
                    if (!open) {
                        return;
                    }
                    batch = tasks;
                    tasks = running;
                    running = batch;
                } finally {
                    lock.unlock();
                }
                Runnable r;
                while ((r = batch.poll()) != null && open) {
                    safeRun(r);
                }
                batch.clear();
                runDueTimers();
            }
        } catch (InterruptedException e) {
            // close() from a clock that interrupts its threads: the loop ends
        } finally {
            lock.lock();
            try {
                open = false;
                tasks.clear();
                running.clear();
                timers.clear();
            } finally {
                lock.unlock();
            }
        }
    }

    /** Whether the earliest live timer is due; drops cancelled ones from the top. Called with the lock held. */
    private boolean timerDue() {
        ScheduledTask t;
        while ((t = timers.peek()) != null && t.cancelled) {
            timers.poll();
        }
        return t != null && t.deadlineNanos <= clock.nanoTime();
    }

    private void runDueTimers() {
        long now = clock.nanoTime();
        while (open) {
            ScheduledTask t;
            lock.lock();
            try {
                t = timers.peek();
                if (t == null || t.deadlineNanos > now) {
                    return;
                }
                timers.poll();
            } finally {
                lock.unlock();
            }
            if (!t.cancelled) {
                safeRun(t.task);
            }
        }
    }

    private void safeRun(Runnable r) {
        try {
            r.run();
        } catch (RuntimeException e) {
            LOG.warn("{}: task failed", thread.getName(), e);
        }
    }

    /**
     * Stops the loop: the task running finishes, nothing queued runs, later submissions are dropped. Waits (wall
     * time, bounded) for the thread to end unless called on it.
     */
    @Override
    public void close() {
        lock.lock();
        try {
            open = false;
            wake.signalAll();
        } finally {
            lock.unlock();
        }
        if (!inLoop()) {
            try {
                thread.join(JOIN_MILLIS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
    }

    @Override
    public boolean isShutdown() {
        return !open;
    }

    /** True once the loop thread has ended. */
    public boolean isTerminated() {
        return !thread.isAlive();
    }
}
