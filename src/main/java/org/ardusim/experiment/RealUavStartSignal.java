package org.ardusim.experiment;

import java.util.concurrent.CountDownLatch;

/**
 * When a real UAV moves from one lifecycle step to the next: the seam for the PC companion's commands. The
 * companion (a later issue) implements it over the network (setup and start datagrams); {@link #immediate()} is
 * {@code --start-now}: every step at once.
 */
public interface RealUavStartSignal {
    /** The steps that wait for a command. */
    enum Step { SETUP, START }

    /**
     * Blocks until {@code step} may begin (true) or {@code stop} is counted down (false).
     *
     * @throws InterruptedException when the calling thread is interrupted
     */
    boolean await(Step step, CountDownLatch stop) throws InterruptedException;

    /** Each step starts at once: {@code --start-now}. */
    static RealUavStartSignal immediate() {
        return (step, stop) -> stop.getCount() > 0;
    }
}
