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
 * {@code --speedup}, which a loaded machine cannot always hold (ten SITL processes on two cores); each of its
 * GLOBAL_POSITION_INT (5 Hz) carries that clock ({@code time_boot_ms}), so how far it advances over a span of wall
 * time says how fast the vehicle runs. The pacer hears every one ({@link CopterListener#onVehicleTime}, on the link
 * loop: it only stamps it with the wall clock), keeps each UAV's last {@link #WINDOW} samples one vehicle second
 * apart, and once a second sets the rate of the experiment clock ({@link ExperimentClock#setRate}) to the median of
 * the UAVs' measured rates, capped at the asked speed-up (vehicles never run faster than asked; a small surplus is
 * measurement noise). UAVs without a recent sample (lost, not connected yet) do not count; with none, the rate stays.
 * Follows at most {@link #MAX_SAMPLED} UAVs, spread over the ids: the vehicles of one run share the machine and run
 * at one pace. (Heartbeats, one per vehicle second, were the first measure: the extra one ArduPilot sends at each
 * mode change made a window read fast.)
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
    /** Per sampled UAV, a ring of wall nanoseconds and the vehicle milliseconds read at them. */
    private final long[][] wall;
    private final long[][] boot;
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
        this.wall = new long[sampled][WINDOW];
        this.boot = new long[sampled][WINDOW];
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
    public void onVehicleTime(int uavId, long timeBootMs) {
        if (uavId < 0 || uavId >= uavCount || uavId % step != 0) {
            return;
        }
        long now = System.nanoTime();
        int i = uavId / step;
        synchronized (this) {
            count[i] = add(wall[i], boot[i], count[i], now, timeBootMs);
        }
    }

    /**
     * Keeps a sample in a UAV's rings when it is a vehicle second or more after the newest kept; a vehicle clock that
     * went back (a reboot) empties them first. Returns the new count of samples kept.
     */
    static int add(long[] wallRing, long[] bootRing, int count, long wallNanos, long bootMs) {
        if (count > 0) {
            long newest = bootRing[(count - 1) % bootRing.length];
            if (bootMs < newest) {
                count = 0;
            } else if (bootMs - newest < 1000) {
                return count;
            }
        }
        wallRing[count % wallRing.length] = wallNanos;
        bootRing[count % bootRing.length] = bootMs;
        return count + 1;
    }

    private void update() {
        try {
            long now = System.nanoTime();
            double[] rates = new double[wall.length];
            int n = 0;
            synchronized (this) {
                for (int i = 0; i < wall.length; i++) {
                    double r = rateOf(wall[i], boot[i], count[i], now);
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
     * One UAV's rate from its kept samples (rings of {@code wallRing.length}, {@code count} kept in all): vehicle
     * seconds per wall second between the oldest and the newest; NaN with fewer than 3 or when the newest is older
     * than 3 of their mean wall spacings.
     */
    static double rateOf(long[] wallRing, long[] bootRing, int count, long nowNanos) {
        int n = Math.min(count, wallRing.length);
        if (n < 3) {
            return Double.NaN;
        }
        int newest = (count - 1) % wallRing.length;
        int oldest = (count - n) % wallRing.length;
        long wallNanos = wallRing[newest] - wallRing[oldest];
        if (wallNanos <= 0) {
            return Double.NaN;
        }
        if (nowNanos - wallRing[newest] > 3 * wallNanos / (n - 1)) {
            return Double.NaN;   // silent: lost or stopped, its rate is unknown now
        }
        return (bootRing[newest] - bootRing[oldest]) * 1e6 / wallNanos;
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
