/**
 * Experiment time: the one clock an experiment runs on, owned by whoever runs the experiment (the simulator's
 * runner, the real UAV's runner, a test) and handed down to every part that needs time — the link loops and the
 * Controllers on them, the embedded fleet's physics loop, the simulated radio medium, the protocols (through
 * {@code protocol.Clock}), the collision detector and the path recorder.
 *
 * <p>Owns: {@link org.ardusim.time.ExperimentClock} (experiment nanoseconds since one zero, sleeps, timed waits on
 * clock-made conditions, waits for futures, the rate and its pacing, experiment threads),
 * {@link org.ardusim.time.ClockKind} (wall, sped up, manual; virtual time is the next kind),
 * {@link org.ardusim.time.ClockCondition} (a condition whose waits are timed in experiment time),
 * {@link org.ardusim.time.ManualClock} (moved only by its owner: tests, lockstep), the scaled wall clock behind
 * {@link org.ardusim.time.ExperimentClock#scaled(double)}, and {@link org.ardusim.time.CpuPinning} (virtual time's
 * threads on one CPU of their own, Linux).
 *
 * <p>May import: the JDK only. Every other package may import this one: it is the bottom of the package graph.
 *
 * <p>Threads: none of its own. Sleeping and waiting threads are the callers'. Processes: CpuPinning runs util-linux's
 * {@code taskset} and {@code chrt} for a moment and waits for them.
 */
package org.ardusim.time;
