package org.ardusim.vehicle;

import org.ardusim.time.ExperimentClock;

/**
 * Keeps the experiment clock at a rate the physics loop can hold: the embedded fleet's side of the paced clock.
 * Every step is due at an experiment instant; when the loop cannot keep up with the asked speed-up (too many
 * vehicles, a loaded machine) it falls behind the clock, and then the clock — the one of the whole experiment — is
 * lowered to what the loop achieves, with some headroom so that it catches up; when the loop has time to spare
 * again the clock is raised back, never above the asked speed-up. So vehicles, Controllers, radio and protocols
 * stay on one time instead of the vehicles lagging behind the others.
 *
 * <p>About every {@link #PERIOD_WALL_NANOS} of wall time the loop's capacity is measured: experiment time advanced
 * per wall second spent not sleeping (stepping, and waiting to be scheduled). Pacing measures the wall clock, which
 * is its purpose; nothing of the experiment's outcome depends on it. Physics thread only.
 */
final class PhysicsPacer {
    /** Wall time between two decisions. */
    static final long PERIOD_WALL_NANOS = 250_000_000L;
    /** The rate is set to this share of the measured capacity, so that a loop behind catches up. */
    static final double HEADROOM = 0.9;
    /** A change smaller than this share of the current rate is not applied (measurement noise). */
    static final double DEADBAND = 0.02;
    /** The lowest rate, as a share of the asked one. */
    static final double FLOOR = 0.01;

    private final ExperimentClock clock;
    private final long behindNanos;
    private long windowStartWall = Long.MIN_VALUE;
    private long sleptWall;
    private long advancedNanos;

    /** {@code stepNanos}: experiment time per physics step; behind = more than 5 steps late. */
    PhysicsPacer(ExperimentClock clock, long stepNanos) {
        this.clock = clock;
        this.behindNanos = 5 * stepNanos;
    }

    /**
     * One step done, {@code stepNanos} of experiment time advanced, {@code lateNanos} behind its due instant (≤ 0:
     * on time), {@code sleptWallNanos} slept before it, at wall time {@code nowWall}.
     */
    void stepped(long nowWall, long stepNanos, long lateNanos, long sleptWallNanos) {
        if (windowStartWall == Long.MIN_VALUE) {
            windowStartWall = nowWall;
            return;
        }
        advancedNanos += stepNanos;
        sleptWall += sleptWallNanos;
        long elapsed = nowWall - windowStartWall;
        if (elapsed < PERIOD_WALL_NANOS) {
            return;
        }
        double next = target(clock.rate(), clock.askedRate(), advancedNanos, elapsed - sleptWall,
                lateNanos > behindNanos);
        if (!Double.isNaN(next)) {
            clock.setRate(next);
        }
        windowStartWall = nowWall;
        sleptWall = 0;
        advancedNanos = 0;
    }

    /**
     * The rate to set, NaN for none: lowered to {@link #HEADROOM} of the capacity (experiment nanoseconds advanced
     * per wall nanosecond not slept) when the loop is behind and cannot hold the current rate; raised towards it, up
     * to the asked rate, when the loop is on time with room to spare.
     */
    static double target(double rate, double asked, long advancedNanos, long busyWallNanos, boolean behind) {
        if (busyWallNanos <= 0 || advancedNanos <= 0) {
            return Double.NaN;
        }
        double capacity = (double) advancedNanos / busyWallNanos;
        double want = Math.max(asked * FLOOR, Math.min(asked, HEADROOM * capacity));
        if (behind && want < rate * (1 - DEADBAND)) {
            return want;
        }
        if (!behind && rate < asked && want > rate * (1 + DEADBAND)) {
            return want;
        }
        return Double.NaN;
    }
}
