package org.ardusim.time;

/** What kind of time an {@link ExperimentClock} keeps; the choice is made once per experiment. */
public enum ClockKind {
    /** Real time: one experiment second per wall second (a real UAV, the simulator at speed-up 1). */
    WALL(true),
    /** Wall time times a speed-up other than 1 (the simulator's {@code simulation.speedup}). */
    SPED_UP(true),
    /** Moves only when its owner moves it ({@link ManualClock}: tests and lockstep hosts). */
    MANUAL(false),
    /**
     * Jumps from one event to the next as soon as every experiment thread waits ({@code simulation.clock =
     * virtual}): as fast as the machine computes, and the same run twice gives the same results.
     */
    VIRTUAL(false);

    private final boolean followsWall;

    ClockKind(boolean followsWall) {
        this.followsWall = followsWall;
    }

    /**
     * Whether this time flows with the wall clock at a rate ({@link ExperimentClock#rate()}), which a pacer may
     * lower when the vehicles cannot keep up; false for time that moves only by events.
     */
    public boolean followsWall() {
        return followsWall;
    }
}
