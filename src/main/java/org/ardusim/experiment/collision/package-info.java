/**
 * The UAV collision detector: {@link org.ardusim.experiment.collision.CollisionDetector} checks snapshots of
 * neutral {@link org.ardusim.experiment.collision.UavPosition}s (local metres) and reports
 * {@link org.ardusim.experiment.collision.CollisionEvent}s. Pure logic: no clock, no threads, no I/O; the runner
 * calls it every {@code collision.periodS} and decides what to do (log, mark, land every UAV).
 *
 * <p>May import: the JDK only.
 */
package org.ardusim.experiment.collision;
