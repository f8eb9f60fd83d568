package org.ardusim.vehicle;

/**
 * Physics-loop figures since start: steps done, simulated seconds, wall seconds, the achieved step rate in
 * simulated time per wall second (Hz of simulated steps), the worst step overrun (how late a step finished after its
 * deadline, ms) and the mean step duration (µs).
 */
public record LoopStats(long steps, double simS, double wallS, double achievedRateHz, double worstOverrunMs,
                        double meanStepUs, long lateSteps) {
}
