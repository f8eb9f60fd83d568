package org.ardusim.radio;

import java.util.concurrent.Callable;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;

/** Runs one blocking radio call on its own thread and lets the test wait for it to block or finish. */
final class Async<T> {

    private final Thread thread;
    private volatile T result;
    private volatile Throwable error;
    private volatile boolean done;

    private Async(String name, Callable<T> call) {
        thread = new Thread(() -> {
            try {
                result = call.call();
            } catch (Throwable t) {
                error = t;
            } finally {
                done = true;
            }
        }, name);
        thread.setDaemon(true);
        thread.start();
    }

    static <T> Async<T> start(String name, Callable<T> call) {
        return new Async<>(name, call);
    }

    static Async<Void> send(Radio radio, int bytes) {
        return start("send-" + radio.uavId(), () -> {
            radio.send(new byte[bytes]);
            return null;
        });
    }

    /** Waits (spinning, bounded by 10 s) until {@code condition} holds. */
    static void awaitCondition(String what, BooleanSupplier condition) {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
        while (!condition.getAsBoolean()) {
            if (System.nanoTime() > deadline) {
                throw new AssertionError("timed out waiting until " + what);
            }
            Thread.onSpinWait();
        }
    }

    boolean isDone() {
        return done;
    }

    /** Waits for the call to finish and returns its result, rethrowing its failure. */
    T join() throws InterruptedException {
        thread.join(TimeUnit.SECONDS.toMillis(10));
        if (!done) {
            throw new AssertionError(thread.getName() + " did not finish");
        }
        if (error != null) {
            throw new AssertionError(thread.getName() + " failed", error);
        }
        return result;
    }

    Throwable failure() throws InterruptedException {
        thread.join(TimeUnit.SECONDS.toMillis(10));
        if (!done) {
            throw new AssertionError(thread.getName() + " did not finish");
        }
        return error;
    }
}
