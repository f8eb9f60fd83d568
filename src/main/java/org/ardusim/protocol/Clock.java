package org.ardusim.protocol;

import java.time.Duration;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import org.ardusim.time.ExperimentClock;

/**
 * Experiment time for protocol code. Every sleep, every timed wait and every "now" of a protocol goes through its
 * clock, so that a run sped up K times sleeps K times less wall time and a fake clock can drive tests. It is the
 * experiment's one clock ({@link ExperimentClock}, handed down by the runner): its zero is the experiment's, shared
 * with the vehicles' telemetry times, the radio and the results.
 */
public interface Clock {

    /** Experiment time, nanoseconds since the experiment clock's zero. */
    long nanoTime();

    /** Experiment time in seconds. */
    default double nowS() {
        return nanoTime() / 1e9;
    }

    /** Sleeps {@code d} of experiment time. */
    default void sleep(Duration d) throws InterruptedException {
        sleepUntil(ExperimentClock.saturatedAdd(nanoTime(), d.toNanos()));
    }

    /** Sleeps {@code millis} of experiment time (the original ArduSim's {@code Tools.waiting}). */
    default void sleepMillis(long millis) throws InterruptedException {
        sleep(Duration.ofMillis(millis));
    }

    /** Sleeps until experiment time {@code nanos}; returns at once when it has passed. */
    void sleepUntil(long nanos) throws InterruptedException;

    /**
     * Waits at most {@code timeout} of experiment time for {@code future} (instead of {@code future.get(timeout)},
     * which would count wall time); true when it completed (normally or not), false when the time ran out.
     */
    default boolean await(CompletableFuture<?> future, Duration timeout) throws InterruptedException {
        try {
            future.get(timeout.toNanos(), TimeUnit.NANOSECONDS);
        } catch (TimeoutException e) {
            return false;
        } catch (ExecutionException | java.util.concurrent.CancellationException e) {
            return true;
        }
        return true;
    }

    /**
     * Where in a period of {@code periodNanos} UAV {@code uavId}'s periodic sends should fall: the ids spread evenly
     * and deterministically over the period (steps of the golden ratio), in [0, period). Start a periodic sender
     * with one sleep of its phase: in virtual time threads wake exactly at their deadlines, so UAVs that begin
     * sending at the same instant with the same period stay in phase and every one of their frames collides — real
     * radios drift apart, and a phase spreads them as a real start would.
     */
    static long phaseNanos(int uavId, long periodNanos) {
        double golden = 0.6180339887498949;
        double f = (uavId * golden) % 1.0;
        return (long) (f * periodNanos);
    }

    /** The protocol-facing view of the experiment clock {@code clock}: same zero, same rate, same waits. */
    static Clock of(ExperimentClock clock) {
        return new ExperimentTime(clock);
    }
}
