package org.ardusim.protocol;

import java.time.Duration;

/**
 * Experiment time for protocol code. Every sleep and every "now" of a protocol goes through its clock, so that a
 * run sped up K times sleeps K times less wall time and a fake clock can drive tests. Time starts at 0 when the
 * experiment's clock was made.
 */
public interface Clock {

    /** Experiment time, nanoseconds since the clock's zero. */
    long nanoTime();

    /** Experiment time in seconds. */
    default double nowS() {
        return nanoTime() / 1e9;
    }

    /** Sleeps {@code d} of experiment time. */
    default void sleep(Duration d) throws InterruptedException {
        sleepUntil(nanoTime() + d.toNanos());
    }

    /** Sleeps {@code millis} of experiment time (the original ArduSim's {@code Tools.waiting}). */
    default void sleepMillis(long millis) throws InterruptedException {
        sleep(Duration.ofMillis(millis));
    }

    /** Sleeps until experiment time {@code nanos}; returns at once when it has passed. */
    void sleepUntil(long nanos) throws InterruptedException;

    /** The wall clock sped up {@code speedup} times (1 = real time), its zero now. */
    static Clock system(double speedup) {
        return new SpedUpClock(speedup);
    }
}
