package org.ardusim.experiment;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeoutException;
import java.util.function.Consumer;
import org.ardusim.copter.CommandResult;
import org.ardusim.copter.Copter;
import org.ardusim.copter.ControllerState;
import org.ardusim.copter.Telemetry;
import org.ardusim.time.ExperimentClock;

/**
 * The one rule both backends and a real UAV start by: wait until every vehicle says it is ready to arm, read from
 * what ArduPilot publishes ({@link Telemetry#readyToArm()}: the SYS_STATUS pre-arm bit, EKF_STATUS_REPORT, the GPS
 * fix, a position) and, where the run needs it, its home. Each vehicle is awaited by
 * {@link Copter#waitUntilAsync} (woken by its telemetry, no polling of the fleet); about once a second a
 * {@link ReadinessProgress} is published for the progress line. A timeout names the UAVs not ready and why
 * (their last PreArm text, {@link org.ardusim.copter.Readiness#why()}); a link lost during the wait names the UAV.
 * The wait, its timeout and the seconds it reports are the experiment clock's (the vehicles' own time, which is
 * what they need: SITL about 30 s of it).
 */
final class ReadinessWait {
    private static final long PROGRESS_NANOS = 1_000_000_000L;

    private final ExperimentClock clock;
    private final List<? extends Copter> copters;
    private final boolean needHome;
    private final Duration timeout;
    private final CountDownLatch stop;
    private final Consumer<ReadinessProgress> progress;

    /**
     * @param clock    the experiment clock (the copters' loop's)
     * @param copters  the vehicles, in UAV order
     * @param needHome also wait for HOME_POSITION (the simulator plans missions from it)
     * @param timeout  longest wait (experiment time)
     * @param stop     counted down to give up (a stop, Ctrl-C)
     * @param progress told about once a second, and once at the end; fast, never throws
     */
    ReadinessWait(ExperimentClock clock, List<? extends Copter> copters, boolean needHome, Duration timeout,
            CountDownLatch stop, Consumer<ReadinessProgress> progress) {
        this.clock = clock;
        this.copters = List.copyOf(copters);
        this.needHome = needHome;
        this.timeout = timeout;
        this.stop = stop;
        this.progress = progress;
    }

    /** Whether one snapshot is ready. */
    boolean ready(Telemetry t) {
        return t.readyToArm() && (!needHome || t.hasHome());
    }

    /** Why one snapshot is not ready, in a few words ({@link Telemetry#whyNotReadyToArm}, or no link, no home). */
    String why(Telemetry t) {
        if (t.state() == ControllerState.LINK_LOST || t.state() == ControllerState.CONNECTING) {
            return "no link";
        }
        if (!t.readyToArm()) {
            return t.whyNotReadyToArm();
        }
        return needHome && !t.hasHome() ? "no home yet" : "ready";
    }

    /**
     * Waits. A UAV whose link drops meanwhile (a busy machine starting a thousand vehicles, a SITL process slow to
     * answer) is waited for again once its link is back, within the same timeout: only a link still down at the
     * timeout, or another failure, ends the wait with an error.
     *
     * @return the experiment seconds waited; negative when the stop latch ended the wait
     * @throws ExperimentException on the timeout (naming the UAVs not ready and why) or a failure meanwhile
     */
    double await() throws ExperimentException {
        long start = clock.nanoTime();
        long deadline = start + timeout.toNanos();
        List<CompletableFuture<CommandResult>> waits = new ArrayList<>(copters.size());
        for (Copter c : copters) {
            waits.add(c.waitUntilAsync(this::ready, timeout, "ready to arm"));
        }
        while (true) {
            long left = deadline - clock.nanoTime();
            for (int i = 0; i < waits.size() && left > 0; i++) {
                CompletableFuture<CommandResult> w = waits.get(i);
                if (w.isDone() && !w.isCancelled() && w.join().status() == CommandResult.Status.LINK_LOST) {
                    waits.set(i, again(copters.get(i), Duration.ofNanos(left)));
                }
            }
            if (waits.stream().allMatch(w -> w.isDone() && w.join().ok())
                    || waits.stream().anyMatch(w -> w.isDone() && !w.join().ok()
                            && w.join().status() != CommandResult.Status.LINK_LOST)
                    || left <= 0) {
                break;
            }
            progress.accept(snapshot((clock.nanoTime() - start) / 1e9));
            try {
                clock.get(CompletableFuture.allOf(waits.toArray(CompletableFuture[]::new)),
                        Math.min(PROGRESS_NANOS, left));
            } catch (TimeoutException e) {
                if (stop.getCount() == 0) {
                    return -1;
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return -1;
            } catch (ExecutionException e) {
                throw new ExperimentException("waiting for the UAVs to be ready to arm: " + e.getCause());
            }
        }
        double waitedS = (clock.nanoTime() - start) / 1e9;
        progress.accept(snapshot(waitedS));
        for (int i = 0; i < waits.size(); i++) {
            CompletableFuture<CommandResult> w = waits.get(i);
            if (w.isDone() && !w.join().ok() && w.join().status() != CommandResult.Status.TIMEOUT) {
                Telemetry t = copters.get(i).telemetry();
                String m = w.join().message();
                String who = m.startsWith("UAV " + t.uavId() + ":") ? "" : "UAV " + t.uavId() + ": ";
                throw new ExperimentException(who + m
                        + (w.join().status() == CommandResult.Status.LINK_LOST ? " (not back within "
                        + timeoutSeconds() + " s, uavs.readyTimeoutS)" : "") + " while waiting to be ready to arm");
            }
        }
        waits.forEach(w -> w.cancel(false));
        if (!waits.stream().allMatch(w -> w.isDone() && !w.isCancelled() && w.join().ok())) {
            throw new ExperimentException(timeoutMessage(waitedS));
        }
        return waitedS;
    }

    /**
     * Whether the link of {@code c} is up within {@code d} of experiment time (a future's own timeout runs on the wall
     * clock: converted at the clock's rate, none with virtual time, whose waits end when the link does).
     */
    static CompletableFuture<Boolean> linkUpWithin(Copter c, ExperimentClock clock, Duration d) {
        long wall = clock.wallNanosFor(d.toNanos());
        CompletableFuture<Void> link = wall == Long.MAX_VALUE ? c.linkUpAsync()
                : c.linkUpAsync().orTimeout(wall, java.util.concurrent.TimeUnit.NANOSECONDS);
        return link.handle((ok, e) -> e == null);
    }

    /** Waits for the link of {@code c} to come back, then for it to be ready, in {@code left} at most. */
    private CompletableFuture<CommandResult> again(Copter c, Duration left) {
        long until = clock.nanoTime() + left.toNanos();
        CompletableFuture<CommandResult> lost = CompletableFuture.completedFuture(
                CommandResult.of(CommandResult.Status.LINK_LOST, "UAV " + c.telemetry().uavId() + ": link lost"));
        return linkUpWithin(c, clock, left)
                .thenCompose(up -> {
                    long rest = until - clock.nanoTime();
                    if (!up || rest <= 0) {
                        return lost;
                    }
                    return c.waitUntilAsync(this::ready, Duration.ofNanos(rest), "ready to arm");
                });
    }

    private String timeoutSeconds() {
        double s = timeout.toMillis() / 1000.0;
        return s == Math.rint(s) ? String.valueOf((long) s) : String.valueOf(s);
    }

    private ReadinessProgress snapshot(double waitedS) {
        int ready = 0;
        List<String> notReady = new ArrayList<>();
        for (Copter c : copters) {
            Telemetry t = c.telemetry();
            if (ready(t)) {
                ready++;
            } else if (notReady.size() < ReadinessProgress.MAX_LISTED) {
                notReady.add("UAV " + t.uavId() + ": " + why(t));
            }
        }
        return new ReadinessProgress(ready, copters.size(), waitedS, notReady);
    }

    /** {@code 2 of 10 UAVs not ready to arm within 120 s (uavs.readyTimeoutS): UAV 3: ...; UAV 7: ...}. */
    private String timeoutMessage(double waitedS) {
        ReadinessProgress p = snapshot(waitedS);
        int missing = p.total() - p.ready();
        String more = missing > p.notReady().size() ? "; and " + (missing - p.notReady().size()) + " more" : "";
        return String.format(Locale.ROOT, "%d of %d UAVs not ready to arm within %s s (uavs.readyTimeoutS): %s%s",
                missing, p.total(), timeoutSeconds(), String.join("; ", p.notReady()), more);
    }
}
