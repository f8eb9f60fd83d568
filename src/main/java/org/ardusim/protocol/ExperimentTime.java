package org.ardusim.protocol;

import java.time.Duration;
import java.util.Objects;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeoutException;
import org.ardusim.time.ExperimentClock;

/** {@link Clock#of}: protocol time is the experiment clock itself, every call forwarded. */
final class ExperimentTime implements Clock {
    private final ExperimentClock clock;

    ExperimentTime(ExperimentClock clock) {
        this.clock = Objects.requireNonNull(clock, "clock");
    }

    @Override
    public long nanoTime() {
        return clock.nanoTime();
    }

    @Override
    public void sleepUntil(long nanos) throws InterruptedException {
        clock.sleepUntil(nanos);
    }

    @Override
    public boolean await(CompletableFuture<?> future, Duration timeout) throws InterruptedException {
        try {
            clock.get(future, timeout.toNanos());
        } catch (TimeoutException e) {
            return false;
        } catch (ExecutionException | java.util.concurrent.CancellationException e) {
            return true;
        }
        return true;
    }

    @Override
    public String toString() {
        return clock.toString();
    }
}
