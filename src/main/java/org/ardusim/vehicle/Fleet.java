package org.ardusim.vehicle;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.locks.LockSupport;
import org.ardusim.vehicle.net.NetServer;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * A fleet of embedded virtual ArduCopters in this JVM: N vehicles, one shared fixed-step physics loop (a thread
 * paced by the wall clock times the speed-up, or no thread at all in lockstep, where {@link #step(int)} advances
 * time) and one selector thread for every TCP port. {@link #close()} stops both threads and closes every socket.
 *
 * <pre>
 *   try (Fleet f = Fleet.start(FleetConfig.of(10))) { ... f.port(3) ... }
 * </pre>
 */
public final class Fleet implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(Fleet.class);
    private final FleetConfig config;
    private final Vehicle[] vehicles;
    private final int[] ports;
    private final NetServer net;
    private final double dt;
    private final Object stepLock = new Object();
    private Thread loop;
    private volatile boolean running;
    private volatile boolean closed;
    // loop statistics (written by the loop thread, read anywhere)
    private volatile long steps;
    private volatile double worstOverrunMs;
    private volatile long lateSteps;
    private volatile long stepNanosTotal;
    private long startWallNanos;
    private final long startupNanos;

    private Fleet(FleetConfig c) throws IOException {
        long t0 = System.nanoTime();
        this.config = c;
        this.dt = 1.0 / c.rateHz();
        this.vehicles = new Vehicle[c.count()];
        this.ports = new int[c.count()];
        this.net = new NetServer();
        try {
            for (int i = 0; i < c.count(); i++) {
                vehicles[i] = new Vehicle(i, sysIdOf(i), c.home(i), dt, c.gpsLockDelayS(), c.seed() * 1_000_003L + i);
                int want = c.basePort() == 0 ? 0 : c.basePort() + 10 * i;
                ports[i] = net.listen(c.host(), want, vehicles[i]);
            }
        } catch (IOException | RuntimeException e) {
            net.close();
            throw e;
        }
        startupNanos = System.nanoTime() - t0;
    }

    /**
     * Creates the vehicles, binds every port and starts the threads.
     * @throws IOException with a one-line message naming the port when one is in use
     */
    public static Fleet start(FleetConfig c) throws IOException {
        Fleet f = new Fleet(c);
        f.net.start();
        f.startWallNanos = System.nanoTime();
        if (!c.lockstep()) {
            f.running = true;
            f.loop = new Thread(f::run, "ardusim-physics");
            f.loop.setDaemon(true);
            f.loop.start();
        }
        LOG.info("{} vehicle(s) on {}:{}{}", c.count(), c.host(), f.ports[0],
                c.count() > 1 ? ".." + f.ports[c.count() - 1] : "");
        return f;
    }

    private void run() {
        long periodNanos = Math.round(dt * 1e9 / config.speedup());
        long base = System.nanoTime();
        long k = 0;
        while (running) {
            long s0 = System.nanoTime();
            synchronized (stepLock) {
                stepAll();
            }
            long s1 = System.nanoTime();
            stepNanosTotal += s1 - s0;
            k++;
            long deadline = base + k * periodNanos;
            long late = s1 - deadline;
            if (late > 0) {
                lateSteps++;
                double ms = late / 1e6;
                if (ms > worstOverrunMs) {
                    worstOverrunMs = ms;
                }
                if (late > 1_000_000_000L) {
                    // more than a second behind: stop trying to catch up
                    base = s1 - k * periodNanos;
                }
            }
            long wait;
            while (running && (wait = deadline - System.nanoTime()) > 0) {
                LockSupport.parkNanos(wait);
            }
        }
    }

    private void stepAll() {
        for (Vehicle v : vehicles) {
            v.step();
        }
        for (Vehicle v : vehicles) {
            v.flush();
        }
        steps++;
    }

    /**
     * MAVLink system id of vehicle i: i+1, wrapping after 255 (ids are 8-bit; every vehicle has its own port, so a
     * GCS per port never sees two vehicles with one id).
     */
    public static int sysIdOf(int i) {
        return i % 255 + 1;
    }

    /** Lockstep only: advances every vehicle by n physics steps on the caller's thread. */
    public void step(int n) {
        if (!config.lockstep()) {
            throw new IllegalStateException("step() is for lockstep fleets; this one runs on the wall clock");
        }
        synchronized (stepLock) {
            for (int i = 0; i < n && !closed; i++) {
                stepAll();
            }
        }
    }

    /** Lockstep only: steps until {@code seconds} of simulated time have passed. */
    public void stepSeconds(double seconds) {
        step((int) Math.round(seconds / dt));
    }

    public int size() {
        return vehicles.length;
    }

    /** The TCP port of vehicle i. */
    public int port(int i) {
        return ports[i];
    }

    public VehicleSnapshot snapshot(int i) {
        return vehicles[i].snapshot();
    }

    public FleetConfig config() {
        return config;
    }

    /** Time taken to create the vehicles and bind their ports (ms). */
    public double startupMs() {
        return startupNanos / 1e6;
    }

    public int connections() {
        return net.connectionCount();
    }

    public LoopStats stats() {
        long n = steps - statsBaseSteps;
        double wall = (System.nanoTime() - startWallNanos) / 1e9;
        return new LoopStats(n, n * dt, wall, wall > 0 ? n / wall : 0, worstOverrunMs,
                n > 0 ? (stepNanosTotal - statsBaseNanos) / 1e3 / n : 0, lateSteps);
    }

    /** Restarts the loop statistics (benchmarks: measure after a warm-up). */
    public void resetStats() {
        synchronized (stepLock) {
            statsBaseSteps = steps;
            statsBaseNanos = stepNanosTotal;
            worstOverrunMs = 0;
            lateSteps = 0;
            startWallNanos = System.nanoTime();
        }
    }

    private long statsBaseSteps;
    private long statsBaseNanos;

    /** Direct access for tests in this package and benchmarks: vehicle i (physics-thread state!). */
    Vehicle vehicle(int i) {
        return vehicles[i];
    }

    /** Runs {@code r} on the physics side, between steps (tests: set parameters, read state consistently). */
    public void withVehicles(Runnable r) {
        synchronized (stepLock) {
            r.run();
        }
    }

    @Override
    public void close() {
        if (closed) {
            return;
        }
        closed = true;
        running = false;
        if (loop != null) {
            LockSupport.unpark(loop);
            try {
                loop.join(5000);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
        net.close();
    }

    /** Ports of every vehicle, for printing. */
    public List<Integer> ports() {
        List<Integer> l = new ArrayList<>(ports.length);
        for (int p : ports) {
            l.add(p);
        }
        return l;
    }
}
