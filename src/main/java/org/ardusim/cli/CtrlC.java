package org.ardusim.cli;

import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

/**
 * What Ctrl-C (SIGINT, {@code systemctl stop}) does while a role runs: a shutdown hook runs the role's stop
 * action, then holds the JVM (up to {@link #GRACE_S} s) until the role has had its last word ({@link #close}: the
 * results written, the outcome printed). Closing also unregisters the hook when the role ends on its own.
 */
final class CtrlC implements AutoCloseable {
    /** The longest the JVM waits after Ctrl-C for the role to finish writing. */
    static final long GRACE_S = 60;

    private final Thread hook;
    private final CountDownLatch done = new CountDownLatch(1);

    private CtrlC(String role, Runnable stop) {
        hook = new Thread(() -> {
            stop.run();
            try {
                done.await(GRACE_S, TimeUnit.SECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }, "ardusim-" + role + "-shutdown");
        Runtime.getRuntime().addShutdownHook(hook);
    }

    /** Registers the hook: on Ctrl-C, {@code stop} runs on it (it must not block for long). */
    static CtrlC onSignal(String role, Runnable stop) {
        return new CtrlC(role, stop);
    }

    /** The role is done: a running hook may let the JVM exit; a hook not yet run is removed. Idempotent. */
    @Override
    public void close() {
        done.countDown();
        try {
            Runtime.getRuntime().removeShutdownHook(hook);
        } catch (IllegalStateException e) {
            // the JVM is shutting down (Ctrl-C): the hook is running
        }
    }
}
