package org.ardusim.experiment;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;
import org.ardusim.copter.Copter;

/**
 * Keeps the {@link PacedClock} on the vehicles' time. ArduPilot (SITL and the embedded vehicle alike) sends one
 * HEARTBEAT per second of its own time, so the spacing of a vehicle's last heartbeats says how fast its clock runs
 * against the wall clock. The pacer samples the Controllers' telemetry often enough to see every heartbeat (at
 * least four times per heartbeat period), keeps each sampled UAV's last {@link #WINDOW} heartbeat times, and about
 * once a second sets the clock's rate to the median of the UAVs' measured rates, capped at the asked speed-up
 * (vehicles never run faster than asked; a small surplus is measurement noise). UAVs without a recent heartbeat
 * (lost, not connected yet) do not count; with none, the rate stays. Follows at most {@link #MAX_SAMPLED} UAVs,
 * spread over the ids: the vehicles of one run share the machine and run at one pace.
 *
 * <p>Thread: {@code ardusim-clock-pacer}, owned by the runner ({@link #close()} stops it).
 */
final class ClockPacer implements AutoCloseable {
    static final int WINDOW = 6;
    static final int MAX_SAMPLED = 32;
    /** A rate differing less than this from the clock's is not applied (measurement noise). */
    static final double DEADBAND = 0.02;

    private final PacedClock clock;
    private final double asked;
    private final List<? extends Copter> sampled;
    private final long[][] beats;
    private final int[] count;
    private final long[] lastSeen;
    private final Consumer<String> log;
    private final ScheduledExecutorService thread;
    private long nextUpdateNanos;
    private double lowest;

    ClockPacer(PacedClock clock, double askedSpeedup, List<? extends Copter> copters, Consumer<String> log) {
        this.clock = clock;
        this.asked = askedSpeedup;
        this.sampled = spread(copters);
        this.beats = new long[sampled.size()][WINDOW];
        this.count = new int[sampled.size()];
        this.lastSeen = new long[sampled.size()];
        this.log = log;
        this.lowest = askedSpeedup;
        long periodNanos = Math.max(1_000_000L, Math.min(100_000_000L, (long) (0.25e9 / askedSpeedup)));
        this.thread = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "ardusim-clock-pacer");
            t.setDaemon(true);
            return t;
        });
        thread.scheduleAtFixedRate(this::tick, periodNanos, periodNanos, TimeUnit.NANOSECONDS);
    }

    private static List<? extends Copter> spread(List<? extends Copter> all) {
        if (all.size() <= MAX_SAMPLED) {
            return List.copyOf(all);
        }
        List<Copter> out = new ArrayList<>(MAX_SAMPLED);
        for (int k = 0; k < MAX_SAMPLED; k++) {
            out.add(all.get(k * all.size() / MAX_SAMPLED));
        }
        return out;
    }

    private void tick() {
        try {
            long now = System.nanoTime();
            for (int i = 0; i < sampled.size(); i++) {
                long hb = sampled.get(i).telemetry().lastHeartbeatNanos();
                if (hb != 0 && hb != lastSeen[i]) {
                    lastSeen[i] = hb;
                    beats[i][count[i] % WINDOW] = hb;
                    count[i]++;
                }
            }
            if (now >= nextUpdateNanos) {
                nextUpdateNanos = now + 1_000_000_000L;
                update(now);
            }
        } catch (RuntimeException e) {
            log.accept("clock pacer: " + e);   // never let the scheduled task die
        }
    }

    private void update(long now) {
        double[] rates = new double[sampled.size()];
        int n = 0;
        for (int i = 0; i < sampled.size(); i++) {
            double r = rateOf(beats[i], count[i], now);
            if (!Double.isNaN(r)) {
                rates[n++] = r;
            }
        }
        if (n == 0) {
            return;
        }
        double median = median(Arrays.copyOf(rates, n));
        double target = Math.max(asked * 0.01, Math.min(asked, median));
        if (Math.abs(target - clock.rate()) > DEADBAND * asked) {
            clock.setRate(target);
            if (target < lowest) {
                lowest = target;
            }
        }
    }

    /**
     * One UAV's rate from its last heartbeats (ring of {@code window.length}, {@code count} seen in all): vehicle
     * seconds per wall second; NaN with fewer than 3 or when the last is older than 3 heartbeat periods.
     */
    static double rateOf(long[] window, int count, long nowNanos) {
        int n = Math.min(count, window.length);
        if (n < 3) {
            return Double.NaN;
        }
        long newest = window[(count - 1) % window.length];
        long oldest = window[(count - n) % window.length];
        if (newest <= oldest) {
            return Double.NaN;
        }
        double periodNanos = (double) (newest - oldest) / (n - 1);
        if (nowNanos - newest > 3 * periodNanos) {
            return Double.NaN;   // silent: lost or stopped, its rate is unknown now
        }
        return 1e9 / periodNanos;
    }

    static double median(double[] v) {
        Arrays.sort(v);
        int m = v.length / 2;
        return v.length % 2 == 1 ? v[m] : (v[m - 1] + v[m]) / 2;
    }

    /** {@code experiment clock paced to the vehicles: lowest 1.70×, now 1.72×, asked 2×}, null when never lowered. */
    String summary() {
        if (lowest >= asked) {
            return null;
        }
        return String.format(Locale.ROOT, "experiment clock paced to the vehicles: lowest %.2f×, last %.2f×, asked %s×",
                lowest, clock.rate(), asked == Math.rint(asked) ? String.valueOf((long) asked) : String.valueOf(asked));
    }

    @Override
    public void close() {
        thread.shutdownNow();
        try {
            thread.awaitTermination(2, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
