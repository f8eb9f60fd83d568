package org.ardusim.copter;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.function.Function;
import java.util.function.Predicate;
import org.ardusim.link.Cancellable;
import org.ardusim.link.EventLoop;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Conditions on telemetry that someone waits for (take-off altitude, goto target, {@code waitUntil},
 * readiness), checked on every new snapshot, each bounded by its own timer on the loop. Loop-confined.
 */
final class Waiters {
    private static final Logger LOG = LoggerFactory.getLogger(Controller.class);

    private static final class Waiter {
        final Predicate<Telemetry> done;
        final Function<Telemetry, String> abort;
        final CompletableFuture<CommandResult> future = new CompletableFuture<>();
        final String what;
        Cancellable timer;

        Waiter(Predicate<Telemetry> done, Function<Telemetry, String> abort, String what) {
            this.done = done;
            this.abort = abort;
            this.what = what;
        }
    }

    private final EventLoop loop;
    private final String uav;
    private final List<Waiter> list = new ArrayList<>();

    Waiters(EventLoop loop, String uav) {
        this.loop = loop;
        this.uav = uav;
    }

    /**
     * Waits until {@code done} holds (SUCCESS), {@code abort} gives a reason (FAILED) or {@code timeout} passes
     * (TIMEOUT); {@code now} is checked at once.
     */
    CompletableFuture<CommandResult> add(Predicate<Telemetry> done, Function<Telemetry, String> abort,
                                         Duration timeout, String what, Telemetry now) {
        Waiter w = new Waiter(done, abort, what);
        if (done.test(now)) {
            w.future.complete(CommandResult.success(what));
            return w.future;
        }
        list.add(w);
        w.timer = loop.schedule(() -> {
            if (list.remove(w)) {
                CommandResult res = CommandResult.of(CommandResult.Status.TIMEOUT, what + " not reached in "
                        + timeout.toMillis() / 1000.0 + " s");
                LOG.info("{}: {}", uav, res);
                w.future.complete(res);
            }
        }, timeout.toNanos());
        return w.future;
    }

    /** Completes every waiter that {@code t} decides. */
    void check(Telemetry t) {
        for (int i = list.size() - 1; i >= 0; i--) {
            Waiter w = list.get(i);
            CommandResult res = null;
            if (w.done.test(t)) {
                res = CommandResult.success(w.what);
            } else if (w.abort != null) {
                String why = w.abort.apply(t);
                if (why != null) {
                    res = CommandResult.of(CommandResult.Status.FAILED, w.what + ": " + why);
                }
            }
            if (res != null) {
                list.remove(i);
                w.timer.cancel();
                if (!res.ok()) {
                    LOG.info("{}: {}", uav, res);
                }
                w.future.complete(res);
            }
        }
    }

    boolean isEmpty() {
        return list.isEmpty();
    }

    /** Completes every waiter with {@code result} (link lost, closed). */
    void failAll(CommandResult result) {
        List<Waiter> ws = new ArrayList<>(list);
        list.clear();
        for (Waiter w : ws) {
            w.timer.cancel();
            w.future.complete(result);
        }
    }
}
