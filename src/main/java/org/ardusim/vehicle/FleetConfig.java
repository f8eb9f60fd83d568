package org.ardusim.vehicle;

import java.util.ArrayList;
import java.util.List;

/**
 * How to start a fleet. Vehicle i listens on {@code host:(basePort + 10·i)} (basePort 0: an ephemeral port each,
 * for tests), is MAVLink system i+1 and boots at {@code homes.get(i)} (the last home repeats). {@code rateHz} is the
 * physics rate (the speed-up is the experiment clock's, given to
 * {@link Fleet#start(FleetConfig, org.ardusim.time.ExperimentClock)}; in lockstep only {@link Fleet#step} moves
 * time); {@code gpsLockDelayS} the simulated time before the vehicle is ready to arm (its boot stages, see
 * {@link BootSequence}, end there: EKF using GPS, pre-arm checks passing), as SITL after about 42 s.
 *
 * <p>{@code inProcess}: the fleet binds no port and starts no network thread; ground stations in this JVM connect
 * through {@link Fleet#connect} instead (host and basePort are then unused), which needs no socket and no wall-clock
 * wait, so the fleet can run on any experiment clock (virtual time).
 */
public record FleetConfig(int count, String host, int basePort, List<Home> homes, double rateHz, boolean lockstep,
                          double gpsLockDelayS, long seed, boolean inProcess) {
    public FleetConfig {
        if (count < 1 || count > 10_000) {
            throw new IllegalArgumentException("count must be 1..10000: " + count);
        }
        if (basePort < 0 || basePort + 10L * (count - 1) > 65535) {
            throw new IllegalArgumentException("ports " + basePort + ".." + (basePort + 10L * (count - 1))
                    + " do not fit below 65536");
        }
        if (!(rateHz >= 10 && rateHz <= 1000)) {
            throw new IllegalArgumentException("physics rate must be 10..1000 Hz: " + rateHz);
        }
        if (homes == null || homes.isEmpty()) {
            homes = List.of(Home.DEFAULT);
        }
        homes = List.copyOf(homes);
    }

    /** A fleet on TCP ports ({@code inProcess} false): the form before in-process links existed. */
    public FleetConfig(int count, String host, int basePort, List<Home> homes, double rateHz, boolean lockstep,
                       double gpsLockDelayS, long seed) {
        this(count, host, basePort, homes, rateHz, lockstep, gpsLockDelayS, seed, false);
    }

    public static FleetConfig of(int count) {
        return new FleetConfig(count, "127.0.0.1", 5760, List.of(Home.DEFAULT), 100, false, 2.0, 1);
    }

    public FleetConfig withBasePort(int p) {
        return new FleetConfig(count, host, p, homes, rateHz, lockstep, gpsLockDelayS, seed, inProcess);
    }

    public FleetConfig withLockstep(boolean l) {
        return new FleetConfig(count, host, basePort, homes, rateHz, l, gpsLockDelayS, seed, inProcess);
    }

    public FleetConfig withHomes(List<Home> h) {
        return new FleetConfig(count, host, basePort, h, rateHz, lockstep, gpsLockDelayS, seed, inProcess);
    }

    public FleetConfig withRateHz(double r) {
        return new FleetConfig(count, host, basePort, homes, r, lockstep, gpsLockDelayS, seed, inProcess);
    }

    public FleetConfig withGpsLockDelayS(double d) {
        return new FleetConfig(count, host, basePort, homes, rateHz, lockstep, d, seed, inProcess);
    }

    public FleetConfig withSeed(long s) {
        return new FleetConfig(count, host, basePort, homes, rateHz, lockstep, gpsLockDelayS, s, inProcess);
    }

    /** With in-process links only (no port, no network thread) or on TCP ports. */
    public FleetConfig withInProcess(boolean on) {
        return new FleetConfig(count, host, basePort, homes, rateHz, lockstep, gpsLockDelayS, seed, on);
    }

    /** Homes on a line eastward, {@code spacingM} apart, starting at {@code first}. */
    public static List<Home> line(Home first, int count, double spacingM) {
        List<Home> l = new ArrayList<>(count);
        for (int i = 0; i < count; i++) {
            l.add(first.offset(0, i * spacingM));
        }
        return l;
    }

    Home home(int i) {
        return homes.get(Math.min(i, homes.size() - 1));
    }
}
