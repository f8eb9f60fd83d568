package org.ardusim.experiment.config;

/** Which kind of time a simulated run keeps (key {@code simulation.clock}). */
public enum ClockChoice {
    /** The wall clock, times {@code simulation.speedup}: the experiment runs in (sped-up) real time. */
    WALL,
    /**
     * Virtual time: the experiment clock jumps to the next event as soon as every experiment thread waits, one
     * thread runs at a time, and the same configuration and seed give the same results folder. The embedded backend
     * only (SITL runs on its own wall clock); {@code simulation.speedup} is not used.
     */
    VIRTUAL
}
