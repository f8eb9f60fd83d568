package org.ardusim.experiment.remote;

import java.util.Optional;
import java.util.concurrent.CountDownLatch;
import java.util.function.Function;
import java.util.function.Supplier;
import org.ardusim.experiment.Emergency;
import org.ardusim.experiment.RealUavStartSignal;
import org.ardusim.experiment.Swarm;

/**
 * A real UAV's end of the control channel: broadcasts its status about twice a second (and at once after each
 * command), takes the companion's authenticated commands addressed to it or to all, ignores everything else,
 * and is the runner's {@link RealUavStartSignal}: SETUP (accepted once, when it names this UAV) ends
 * {@link #awaitSetup}, START (after SETUP) ends {@link #awaitStart}; emergencies go to the handler at any time.
 * A command seen twice (the companion resends until acknowledged) is acted on once and acknowledged again.
 * Threads: {@code uav-control-receive}, {@code uav-control-status}; {@link #close} stops both.
 */
public final class UavControlEndpoint implements RealUavStartSignal, AutoCloseable {

    /**
     * Binds the control port and starts its threads.
     *
     * @param uavId     this UAV's real id
     * @param config    the control channel
     * @param status    the UAV's current status (its ack fields are filled in here); called from the status thread
     * @param emergency runs an emergency, returns the one-line acknowledgement text; called from the receive thread
     */
    public UavControlEndpoint(int uavId, ControlConfig config, Supplier<UavStatus> status,
            Function<Emergency, String> emergency) {
        throw new UnsupportedOperationException("skeleton");
    }

    @Override
    public Optional<Swarm> awaitSetup(CountDownLatch stop) throws InterruptedException {
        throw new UnsupportedOperationException("skeleton");
    }

    @Override
    public boolean awaitStart(CountDownLatch stop) throws InterruptedException {
        throw new UnsupportedOperationException("skeleton");
    }

    /** Datagrams on the port that were not ours or failed authentication. */
    public long rejectedDatagrams() {
        throw new UnsupportedOperationException("skeleton");
    }

    @Override
    public void close() {
        throw new UnsupportedOperationException("skeleton");
    }
}
