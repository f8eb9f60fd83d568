package org.ardusim.link;

import java.util.concurrent.Executor;
import org.ardusim.time.ExperimentClock;

/**
 * A single-threaded executor with timers. Everything a link (and the Controller above it) owns is touched
 * only by tasks of its loop, so none of that state needs locks. {@link #execute} and {@link #schedule} may
 * be called from any thread; tasks run in submission order, must be short and must never block.
 */
public interface EventLoop extends Executor {
    /** Runs {@code task} on the loop, after the tasks already submitted. */
    @Override
    void execute(Runnable task);

    /** Runs {@code task} on the loop once, {@code delayNanos} from now (by {@link #nanoTime()}). */
    Cancellable schedule(Runnable task, long delayNanos);

    /**
     * The loop's time, monotonic nanoseconds: its {@link #clock()}'s experiment time, so that timers, timeouts and
     * the telemetry's timestamps are on the experiment's one clock.
     */
    default long nanoTime() {
        return clock().nanoTime();
    }

    /**
     * The experiment clock the loop's timers run on (the one its owner hands down); threads that block on what
     * the loop completes (a Copter future) wait through it.
     */
    ExperimentClock clock();

    /** True when called from a task of this loop. */
    boolean inLoop();

    /** True once the loop no longer runs tasks (closed); owners of loop state may then touch it directly. */
    default boolean isShutdown() {
        return false;
    }
}
