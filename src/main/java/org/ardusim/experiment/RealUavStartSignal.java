package org.ardusim.experiment;

import java.util.Optional;
import java.util.concurrent.CountDownLatch;

/**
 * When a real UAV moves from one lifecycle step to the next: the seam for the PC companion's commands.
 * {@code org.ardusim.experiment.remote.UavControlEndpoint} implements it over the network (setup and start
 * datagrams); {@link #immediate} is {@code --start-now}: every step at once, the UAV alone in its swarm.
 */
public interface RealUavStartSignal {

    /**
     * Blocks until the setup command arrives (the swarm it names) or {@code stop} is counted down (empty).
     *
     * @throws InterruptedException when the calling thread is interrupted
     */
    Optional<Swarm> awaitSetup(CountDownLatch stop) throws InterruptedException;

    /**
     * Blocks until the start command arrives (true) or {@code stop} is counted down (false).
     *
     * @throws InterruptedException when the calling thread is interrupted
     */
    boolean awaitStart(CountDownLatch stop) throws InterruptedException;

    /** Each step starts at once ({@code --start-now}): UAV {@code id} alone. */
    static RealUavStartSignal immediate(int id) {
        return new RealUavStartSignal() {
            @Override
            public Optional<Swarm> awaitSetup(CountDownLatch stop) {
                return stop.getCount() > 0 ? Optional.of(Swarm.alone(id)) : Optional.empty();
            }

            @Override
            public boolean awaitStart(CountDownLatch stop) {
                return stop.getCount() > 0;
            }
        };
    }
}
