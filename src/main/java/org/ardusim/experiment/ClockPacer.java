package org.ardusim.experiment;

import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;
import org.ardusim.copter.Copter;
import org.ardusim.copter.CopterListener;
import org.ardusim.time.ExperimentClock;

/**
 * Keeps the experiment clock on the SITL processes' time. ArduPilot SITL runs its own clock at its own
 * {@code --speedup}, which a loaded machine cannot always hold (ten SITL processes on two cores); it sends one
 * HEARTBEAT per second of that time, so the spacing of a vehicle's heartbeats says how fast its clock runs against
 * the wall clock. The pacer hears every heartbeat ({@link CopterListener#onHeartbeat}, on the link loop: it only
 * stamps it with the wall clock), keeps each UAV's last {@link #WINDOW} heartbeat times, and once a second sets the
 * rate of the experiment clock ({@link ExperimentClock#setRate}) to the median of the UAVs' measured rates, capped at
 * the asked speed-up (vehicles never run faster than asked; a small surplus is measurement noise). UAVs without a
 * recent heartbeat (lost, not connected yet) do not count; with none, the rate stays. Follows at most
 * {@link #MAX_SAMPLED} UAVs, spread over the ids: the vehicles of one run share the machine and run at one pace.
 * The embedded fleet needs no pacer: its physics loop runs on the experiment clock and lowers it itself.
 *
 * <p>Measuring against the wall clock is the pacer's purpose; nothing of the experiment reads it. Thread:
 * {@code ardusim-clock-pacer}, owned by the runner ({@link #close()} stops it).
 */
final class ClockPacer implements CopterListener, AutoCloseable {
    static final int WINDOW = 6;
    static final int MAX_SAMPLED = 32;
    /** A rate differing less than this share of the asked one from the clock's is not applied (noise). */
    static final double DEADBAND = 0.02;

    private final ExperimentClock clock;
    private final double asked;
    private final int uavCount;
    private final int step;
    private final long[][] beats;
    private final int[] count;
    private final Consumer<String> log;
    private final ScheduledExecutorService thread;

    /** Listens to every copter of {@code copters} (UAV ids 0..n-1) and starts the pacing thread. */
    ClockPacer(ExperimentClock clock, List<? extends Copter> copters, Consumer<String> log) {
        this.clock = clock;
        this.asked = clock.askedRate();
        this.uavCount = copters.size();
        this.step = Math.max(1, (uavCount + MAX_SAMPLED - 1) / MAX_SAMPLED);
        int sampled = (uavCount + step - 1) / step;
        this.beats = new long[sampled][WINDOW];
        this.count = new int[sampled];
        this.log = log;
        this.thread = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "ardusim-clock-pacer");
            t.setDaemon(true);
            return t;
        });
        for (Copter c : copters) {
            c.addListener(this);
        }
        thread.scheduleAtFixedRate(this::update, 1, 1, TimeUnit.SECONDS);
    }

    @Override
    public void onHeartbeat(int uavId) {
        if (uavId < 0 || uavId >= uavCount || uavId % step != 0) {
            return;
        }
        long now = System.nanoTime();
        int i = uavId / step;
        synchronized (this) {
            beats[i][count[i] % WINDOW] = now;
            count[i]++;
        }
    }

    private void update() {
        try {
            long now = System.nanoTime();
            double[] rates = new double[beats.length];
            int n = 0;
            synchronized (this) {
                for (int i = 0; i < beats.length; i++) {
                    double r = rateOf(beats[i], count[i], now);
                    if (!Double.isNaN(r)) {
                        rates[n++] = r;
                    }
                }
            }
            if (n == 0) {
                return;
            }
            double target = target(median(Arrays.copyOf(rates, n)), asked, clock.rate());
            if (!Double.isNaN(target)) {
                clock.setRate(target);
            }
        } catch (RuntimeException e) {
            log.accept("clock pacer: " + e);   // never let the scheduled task die
        }
    }

    /** The rate to set from the vehicles' median rate: capped at the asked one, floored at 1 % of it; NaN for none. */
    static double target(double median, double asked, double current) {
        double target = Math.max(asked * 0.01, Math.min(asked, median));
        return Math.abs(target - current) > DEADBAND * asked ? target : Double.NaN;
    }

    /**
     * One UAV's rate from its last heartbeats (ring of {@code window.length}, {@code count} seen in all, wall
     * nanoseconds): vehicle seconds per wall second; NaN with fewer than 3 or when the last is older than 3
     * heartbeat periods.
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

    /**
     * {@code experiment clock paced to the vehicles: lowest 1.70×, last 1.72×, asked 2×}, null when it was never
     * lowered (by this pacer or by the embedded fleet's physics loop).
     */
    static String summary(ExperimentClock clock) {
        double asked = clock.askedRate();
        if (!clock.kind().followsWall() || clock.lowestRate() >= asked) {
            return null;
        }
        String askedText = asked == Math.rint(asked) ? String.valueOf((long) asked) : String.valueOf(asked);
        return String.format(Locale.ROOT,
                "experiment clock paced to the vehicles: lowest %.2f×, last %.2f×, asked %s×", clock.lowestRate(),
                clock.rate(), askedText);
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
