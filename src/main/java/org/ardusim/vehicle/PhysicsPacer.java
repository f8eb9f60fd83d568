package org.ardusim.vehicle;

import org.ardusim.time.ExperimentClock;

/**
 * Keeps the experiment clock's rate at what the physics loop achieves: the embedded fleet's side of the paced clock.
 * The loop holds the clock at most a couple of steps ahead of the vehicles ({@link ExperimentClock#holdAt}), so
 * when it cannot keep up with the asked speed-up (too many vehicles, a loaded machine) the clock waits for it and
 * loses time. This pacer turns that into the clock's rate, so that sleeps and waits are computed at the speed the
 * experiment really runs and the run log can say how fast that was: about every {@link #PERIOD_WALL_NANOS} of wall
 * time, when the clock was held for more than {@link #DEADBAND} of the window while the loop was busy (it could not
 * keep up, rather than wake up late), the rate is lowered to the experiment time the loop advanced per wall second,
 * by at most {@link #MAX_LOWER} per decision; when it was not held and the loop had time to spare, the rate
 * is raised again (at most {@link #MAX_RAISE} times per window, up to the asked speed-up) towards
 * {@link #HEADROOM} of the loop's capacity (experiment time advanced per wall second not spent sleeping).
 *
 * <p>Pacing measures the wall clock, which is its purpose; nothing of the experiment's outcome depends on it (the
 * hold alone keeps vehicles and experiment on one time). Physics thread only.
 */
final class PhysicsPacer {
    /** Wall time between two decisions. */
    static final long PERIOD_WALL_NANOS = 500_000_000L;
    /** A raise aims at this share of the measured capacity. */
    static final double HEADROOM = 0.9;
    /** The largest raise per decision (a probe: too far, and the next decision lowers it again). */
    static final double MAX_RAISE = 1.25;
    /**
     * The deepest cut per decision, as a share of the current rate: one window is no proof of capacity (a single
     * step stalled for seconds, by a collector pause or the machine, would otherwise drop the rate to the floor and
     * take tens of windows to climb back); a loop that really is that slow is cut again in the next window.
     */
    static final double MAX_LOWER = 0.5;
    /** Held time, or a change, smaller than this share is measurement noise. */
    static final double DEADBAND = 0.02;
    /**
     * The share of the window the loop must have been busy (stepping, or waiting for a processor) for a hold to
     * lower the rate: a loop that mostly slept was held by threads' wake-up latency on a loaded machine, which a
     * lower rate would not cure, only slow down.
     */
    static final double BUSY = 0.8;
    /** The lowest rate, as a share of the asked one. */
    static final double FLOOR = 0.01;

    private final ExperimentClock clock;
    private long windowStartWall = Long.MIN_VALUE;
    private long heldAtStart;
    private long sleptWall;
    private long advancedNanos;

    PhysicsPacer(ExperimentClock clock) {
        this.clock = clock;
    }

    /**
     * One step done at wall time {@code nowWall}, {@code stepNanos} of experiment time advanced,
     * {@code sleptWallNanos} slept before it.
     */
    void stepped(long nowWall, long stepNanos, long sleptWallNanos) {
        if (windowStartWall == Long.MIN_VALUE) {
            windowStartWall = nowWall;
            heldAtStart = clock.heldNanos();
            return;
        }
        advancedNanos += stepNanos;
        sleptWall += sleptWallNanos;
        long elapsed = nowWall - windowStartWall;
        if (elapsed < PERIOD_WALL_NANOS) {
            return;
        }
        long held = clock.heldNanos();
        double next = target(clock.rate(), clock.askedRate(), advancedNanos, elapsed, elapsed - sleptWall,
                held - heldAtStart);
        if (!Double.isNaN(next)) {
            clock.setRate(next);
            nowWall = System.nanoTime();   // what the change itself took is no part of the next window
        }
        windowStartWall = nowWall;
        heldAtStart = held;
        sleptWall = 0;
        advancedNanos = 0;
    }

    /**
     * The rate to set, NaN for none, from one window: {@code advancedNanos} of experiment time stepped in
     * {@code elapsedWallNanos} of wall time, {@code busyWallNanos} of it not sleeping, the clock held for
     * {@code heldNanos} of experiment time.
     */
    static double target(double rate, double asked, long advancedNanos, long elapsedWallNanos, long busyWallNanos,
            long heldNanos) {
        if (elapsedWallNanos <= 0 || advancedNanos <= 0) {
            return Double.NaN;
        }
        if (heldNanos > DEADBAND * rate * elapsedWallNanos && busyWallNanos >= BUSY * elapsedWallNanos) {
            double achieved = (double) advancedNanos / elapsedWallNanos;
            double want = Math.max(Math.max(asked * FLOOR, rate * MAX_LOWER), Math.min(asked, achieved));
            return want < rate * (1 - DEADBAND) ? want : Double.NaN;
        }
        if (rate < asked && busyWallNanos > 0) {
            double capacity = (double) advancedNanos / busyWallNanos;
            double want = Math.min(asked, Math.min(rate * MAX_RAISE, HEADROOM * capacity));
            return want > rate * (1 + DEADBAND) ? want : Double.NaN;
        }
        return Double.NaN;
    }
}
