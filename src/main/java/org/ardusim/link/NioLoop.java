package org.ardusim.link;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.channels.ClosedSelectorException;
import java.nio.channels.SelectableChannel;
import java.nio.channels.SelectionKey;
import java.nio.channels.Selector;
import java.util.Iterator;
import java.util.PriorityQueue;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;
import org.ardusim.time.ExperimentClock;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * One selector thread serving many links: reads, writes, posted tasks and timers all run on it, so a
 * thousand TCP links cost one thread. Timers live in a heap touched only by the loop; a cancelled timer is
 * simply skipped when its deadline comes. Timers are in the experiment time of the loop's
 * {@link ExperimentClock}: the selector sleeps the wall time the next deadline is away at the clock's rate, and
 * at most {@link #MAX_SELECT_NANOS}, so a change of the rate (a paced clock) is followed.
 *
 * <p>Owner: whoever creates it closes it ({@link #close()} stops the thread and closes every channel still
 * registered, so no socket outlives the loop).
 */
public final class NioLoop implements EventLoop, AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(NioLoop.class);
    private static final AtomicLong COUNTER = new AtomicLong();
    /** Longest wall time the selector sleeps while a timer is pending. */
    static final long MAX_SELECT_NANOS = 50_000_000L;

    /** Called on the loop when a registered channel is ready. */
    interface Ready {
        void onReady(SelectionKey key);
    }

    private final Selector selector;
    private final ExperimentClock clock;
    private final Thread thread;
    private final ConcurrentLinkedQueue<Runnable> tasks = new ConcurrentLinkedQueue<>();
    private final PriorityQueue<ScheduledTask> timers = new PriorityQueue<>();
    private final AtomicBoolean wakeupNeeded = new AtomicBoolean();
    private final AtomicLong order = new AtomicLong();
    private final ByteBuffer readBuffer = ByteBuffer.allocateDirect(64 * 1024);
    private volatile boolean running = true;
    private volatile long maxTimerLagNanos;

    /** A loop on its own wall clock (tests, tools outside an experiment). */
    public NioLoop() {
        this("ardusim-link-" + COUNTER.incrementAndGet());
    }

    /** A loop named {@code threadName} on its own wall clock. */
    public NioLoop(String threadName) {
        this(threadName, ExperimentClock.wall());
    }

    /** A loop named {@code threadName} whose timers run on {@code clock} (the experiment's). */
    public NioLoop(String threadName, ExperimentClock clock) {
        this.clock = java.util.Objects.requireNonNull(clock, "clock");
        if (!clock.kind().followsWall()) {
            throw new IllegalArgumentException("a selector loop needs a clock that flows with the wall clock, not "
                    + clock.kind());
        }
        try {
            selector = Selector.open();
        } catch (IOException e) {
            throw new UncheckedIOException("cannot open a selector", e);
        }
        thread = new Thread(this::run, threadName);
        thread.setDaemon(true);
        thread.start();
    }

    @Override
    public void execute(Runnable task) {
        if (!running) {
            return;
        }
        tasks.add(task);
        if (Thread.currentThread() != thread && wakeupNeeded.compareAndSet(false, true)) {
            selector.wakeup();
        }
    }

    @Override
    public Cancellable schedule(Runnable task, long delayNanos) {
        ScheduledTask t = new ScheduledTask(nanoTime() + Math.max(0, delayNanos), order.incrementAndGet(), task);
        if (inLoop()) {
            timers.add(t);
        } else {
            execute(() -> timers.add(t));
        }
        return t;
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

    /** Number of channels registered with this loop (for leak checks). */
    public int registeredChannels() {
        try {
            return selector.keys().size();
        } catch (ClosedSelectorException e) {
            return 0;
        }
    }

    /** Registers a channel; loop only. */
    SelectionKey register(SelectableChannel ch, int ops, Ready ready) throws IOException {
        return ch.register(selector, ops, ready);
    }

    /** A read buffer shared by every link of this loop; loop only, valid during one read. */
    ByteBuffer readBuffer() {
        return readBuffer;
    }

    private void run() {
        try {
            while (running) {
                long waitMs = nextTimerDelayMillis();
                wakeupNeeded.set(false);
                if (!tasks.isEmpty() || waitMs == 0) {
                    selector.selectNow();
                } else {
                    selector.select(waitMs < 0 ? 0 : waitMs);
                }
                wakeupNeeded.set(true);
                processKeys();
                runTasks();
                runTimers();
            }
        } catch (IOException | ClosedSelectorException e) {
            if (running) {
                LOG.error("{}: selector failed, loop stops", thread.getName(), e);
            }
        } finally {
            closeAll();
        }
    }

    /**
     * -1 when no timer, 0 when one is due, else the wall milliseconds (at least 1) to the next deadline at the
     * clock's rate, at most {@link #MAX_SELECT_NANOS}.
     */
    private long nextTimerDelayMillis() {
        ScheduledTask t;
        while ((t = timers.peek()) != null && t.cancelled) {
            timers.poll();
        }
        if (t == null) {
            return -1;
        }
        long d = t.deadlineNanos - nanoTime();
        if (d <= 0) {
            return 0;
        }
        long wall = Math.min(clock.wallNanosFor(d), MAX_SELECT_NANOS);
        return Math.max(1, TimeUnit.NANOSECONDS.toMillis(wall + 999_999));
    }

    private void processKeys() {
        Iterator<SelectionKey> it = selector.selectedKeys().iterator();
        while (it.hasNext()) {
            SelectionKey k = it.next();
            it.remove();
            Object a = k.attachment();
            if (a instanceof Ready r && k.isValid()) {
                try {
                    r.onReady(k);
                } catch (RuntimeException e) {
                    LOG.warn("{}: channel handler failed", thread.getName(), e);
                }
            }
        }
    }

    private void runTasks() {
        Runnable r;
        int budget = 10_000;
        while (budget-- > 0 && (r = tasks.poll()) != null) {
            safeRun(r);
        }
    }

    private void runTimers() {
        long now = nanoTime();
        ScheduledTask t;
        while ((t = timers.peek()) != null && t.deadlineNanos <= now) {
            timers.poll();
            if (!t.cancelled) {
                long lag = now - t.deadlineNanos;
                if (lag > maxTimerLagNanos) {
                    maxTimerLagNanos = lag;
                }
                safeRun(t.task);
            }
        }
    }

    /** The longest a timer fired after its deadline so far: how far behind this loop has been (experiment ns). */
    public long maxTimerLagNanos() {
        return maxTimerLagNanos;
    }

    private void safeRun(Runnable r) {
        try {
            r.run();
        } catch (RuntimeException e) {
            LOG.warn("{}: task failed", thread.getName(), e);
        }
    }

    private void closeAll() {
        try {
            for (SelectionKey k : selector.keys()) {
                try {
                    k.channel().close();
                } catch (IOException e) {
                    LOG.debug("closing channel", e);
                }
            }
            selector.close();
        } catch (IOException | ClosedSelectorException e) {
            LOG.debug("closing selector", e);
        }
        tasks.clear();
        timers.clear();
    }

    /** Stops the loop thread and closes every channel it still serves; waits for the thread unless called on it. */
    @Override
    public void close() {
        running = false;
        selector.wakeup();
        if (!inLoop()) {
            try {
                thread.join(5000);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
    }

    @Override
    public boolean isShutdown() {
        return !running;
    }

    /** True once the loop thread has ended. */
    public boolean isTerminated() {
        return !thread.isAlive();
    }
}
