package org.ardusim.gui;

import java.awt.Window;
import java.lang.reflect.InvocationTargetException;
import java.time.Duration;
import java.util.concurrent.Callable;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.BooleanSupplier;
import javax.swing.SwingUtilities;

/** Test helpers: run on the event thread and wait for conditions checked there. */
public final class Edt {
    private Edt() {
    }

    /** Runs {@code c} on the event thread and returns its result (exceptions rethrown). */
    public static <T> T call(Callable<T> c) {
        AtomicReference<T> result = new AtomicReference<>();
        AtomicReference<Throwable> failure = new AtomicReference<>();
        try {
            SwingUtilities.invokeAndWait(() -> {
                try {
                    result.set(c.call());
                } catch (Throwable t) {
                    failure.set(t);
                }
            });
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException(e);
        } catch (InvocationTargetException e) {
            throw new IllegalStateException(e.getCause());
        }
        if (failure.get() instanceof RuntimeException r) {
            throw r;
        }
        if (failure.get() instanceof Error err) {
            throw err;
        }
        if (failure.get() != null) {
            throw new IllegalStateException(failure.get());
        }
        return result.get();
    }

    /** Runs {@code r} on the event thread and waits for it. */
    public static void run(Runnable r) {
        call(() -> {
            r.run();
            return null;
        });
    }

    /**
     * Waits until {@code condition} (evaluated on the event thread, after the events queued before it) holds;
     * fails with {@code what} after {@code timeout}.
     */
    public static void await(String what, Duration timeout, BooleanSupplier condition) {
        long deadline = System.nanoTime() + timeout.toNanos();
        while (!call(condition::getAsBoolean)) {
            if (System.nanoTime() > deadline) {
                throw new AssertionError("timed out after " + timeout.toMillis() + " ms waiting for " + what);
            }
            Thread.onSpinWait();
            try {
                Thread.sleep(5); // polling interval of the condition, not a synchronisation
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new AssertionError("interrupted waiting for " + what);
            }
        }
    }

    /** Waits until a window of {@code type} shows and returns it. */
    public static <W extends Window> W awaitWindow(String what, Duration timeout, Class<W> type) {
        await(what, timeout, () -> {
            for (Window w : Window.getWindows()) {
                if (type.isInstance(w) && w.isShowing()) {
                    return true;
                }
            }
            return false;
        });
        return call(() -> {
            for (Window w : Window.getWindows()) {
                if (type.isInstance(w) && w.isShowing()) {
                    return type.cast(w);
                }
            }
            throw new AssertionError(what + " closed again");
        });
    }

    /** Disposes every window still open (after a test). */
    public static void disposeAll() {
        run(() -> {
            for (Window w : Window.getWindows()) {
                w.dispose();
            }
        });
    }
}
