package org.ardusim.vehicle;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.WritableByteChannel;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Executor;
import java.util.function.Consumer;
import org.ardusim.time.ClockKind;
import org.ardusim.time.ExperimentClock;
import org.ardusim.vehicle.net.LocalServer;
import org.ardusim.vehicle.net.NetServer;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * A fleet of embedded virtual ArduCopters in this JVM: N vehicles, one shared fixed-step physics loop (a thread on
 * the experiment clock: step k is due at the clock's start time + k·dt; the loop holds the clock at most
 * {@link #HOLD_NANOS} ahead of the vehicles, so experiment time never runs away from them, and lowers the
 * clock's rate to what it achieves when it cannot keep up, see {@link PhysicsPacer}; or no thread at all in
 * lockstep, where {@link #step(int)} advances time) and one selector thread for every TCP port. {@link #close()} stops
 * both threads and closes every socket.
 *
 * <p>In process ({@link FleetConfig#inProcess()}) there is no port and no network thread: ground stations in this JVM
 * connect with {@link #connect}, which any fleet also accepts. Such a fleet can run on a clock that does not follow
 * the wall, {@link ClockKind#VIRTUAL} (the physics loop an experiment thread that sleeps on the clock, never held
 * nor paced: those are wall-time pacing), or in lockstep.
 *
 * <pre>
 *   try (Fleet f = Fleet.start(FleetConfig.of(10), ExperimentClock.scaled(5))) { ... f.port(3) ... }
 * </pre>
 */
public final class Fleet implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(Fleet.class);
    /**
     * How far experiment time may run ahead of the vehicles before the clock is held: 100 ms, half a position report
     * period (at least two physics steps), so that a thread's usual wake-up latency does not hold the clock at
     * moderate speed-ups (10 ms of wall time at 10×) while no Controller timeout (1 s and more) can see the lag.
     */
    static final long HOLD_NANOS = 100_000_000L;
    private final FleetConfig config;
    private final ExperimentClock clock;
    private final Vehicle[] vehicles;
    private final int[] ports;
    /** The TCP side; null in process. */
    private final NetServer net;
    private final LocalServer local = new LocalServer();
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

    private Fleet(FleetConfig c, ExperimentClock clock) throws IOException {
        long t0 = System.nanoTime();
        this.config = c;
        this.clock = java.util.Objects.requireNonNull(clock, "clock");
        this.dt = 1.0 / c.rateHz();
        this.vehicles = new Vehicle[c.count()];
        this.ports = new int[c.count()];
        this.net = c.inProcess() ? null : new NetServer();
        try {
            for (int i = 0; i < c.count(); i++) {
                vehicles[i] = new Vehicle(i, sysIdOf(i), c.home(i), dt, c.gpsLockDelayS(), c.seed() * 1_000_003L + i);
                if (net == null) {
                    ports[i] = -1;
                } else {
                    int want = c.basePort() == 0 ? 0 : c.basePort() + 10 * i;
                    ports[i] = net.listen(c.host(), want, vehicles[i]);
                }
            }
        } catch (IOException | RuntimeException e) {
            if (net != null) {
                net.close();
            }
            throw e;
        }
        startupNanos = System.nanoTime() - t0;
    }

    /**
     * Creates the vehicles, binds every port (none in process) and starts the threads; the physics loop on its own
     * wall clock (a lockstep fleet needs no clock).
     * @throws IOException with a one-line message naming the port when one is in use
     */
    public static Fleet start(FleetConfig c) throws IOException {
        return start(c, ExperimentClock.wall());
    }

    /**
     * Creates the vehicles, binds every port (none in process) and starts the threads; the physics loop on
     * {@code clock}, the experiment's (its speed-up is the fleet's): a clock that follows the wall, or a
     * {@link ClockKind#VIRTUAL} one; a {@link ClockKind#MANUAL} clock needs a lockstep fleet.
     * @throws IOException with a one-line message naming the port when one is in use
     * @throws IllegalArgumentException for a manual clock without lockstep
     */
    public static Fleet start(FleetConfig c, ExperimentClock clock) throws IOException {
        Fleet f = new Fleet(c, clock);
        if (f.net != null) {
            f.net.start();
        }
        f.startWallNanos = System.nanoTime();
        if (!c.lockstep()) {
            if (!clock.kind().followsWall() && clock.kind() != ClockKind.VIRTUAL) {
                f.close();
                throw new IllegalArgumentException("a physics loop on its own thread needs a clock that flows, not "
                        + clock.kind() + " (use lockstep)");
            }
            f.running = true;
            f.loop = clock.newThread("ardusim-physics", f::run);
            f.loop.setDaemon(true);
            f.loop.start();
        }
        if (f.net == null) {
            LOG.info("{} vehicle(s) in process", c.count());
        } else {
            LOG.info("{} vehicle(s) on {}:{}{}", c.count(), c.host(), f.ports[0],
                    c.count() > 1 ? ".." + f.ports[c.count() - 1] : "");
        }
        return f;
    }

    private void run() {
        long stepNanos = Math.round(dt * 1e9);
        long ahead = Math.max(HOLD_NANOS, 2 * stepNanos);
        boolean wall = clock.kind().followsWall();   // else (virtual time) the clock waits for us: no hold, no pacer
        PhysicsPacer pacer = wall ? new PhysicsPacer(clock) : null;
        long base = clock.nanoTime();
        if (wall) {
            clock.holdAt(base + ahead);
        }
        long k = 0;
        long slept = 0;
        try {
            while (running) {
                long s0 = System.nanoTime();
                synchronized (stepLock) {
                    stepAll();
                }
                long s1 = System.nanoTime();
                stepNanosTotal += s1 - s0;
                k++;
                long due = base + k * stepNanos;
                if (wall) {
                    clock.holdAt(due + ahead);   // the vehicles are at `due`: time may not run much beyond
                }
                long late = clock.nanoTime() - due;
                if (late > 0) {
                    lateSteps++;
                    double ms = (wall ? clock.wallNanosFor(late) : late) / 1e6;
                    if (ms > worstOverrunMs) {
                        worstOverrunMs = ms;
                    }
                }
                if (pacer != null) {
                    pacer.stepped(s1, stepNanos, slept);
                }
                long z0 = System.nanoTime();
                clock.sleepUntil(due);
                slept = System.nanoTime() - z0;
            }
        } catch (InterruptedException e) {
            // close(): the loop ends
        } finally {
            if (wall) {
                clock.holdAt(Long.MAX_VALUE);   // the experiment's time goes on without the vehicles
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

    /** The TCP port of vehicle i; -1 in process (no port is bound). */
    public int port(int i) {
        return ports[i];
    }

    /**
     * Connects a ground station in this JVM to vehicle i, with no socket: what a TCP client of its port is to the
     * vehicle (the same parser; it sees the connection open and close). The vehicle's bytes are copied and handed
     * to {@code toGcs} as tasks of {@code executor} (the GCS's link loop), within a bounded window: beyond it the
     * vehicle drops its newest frames and counts them, the physics thread never blocks. When the fleet closes,
     * {@code closedByVehicle} gets the reason, also on {@code executor}. Returns the GCS's end: its writes go to
     * the vehicle (parsed on the writer's thread, any thread), closing it closes the connection.
     * Glue for {@code org.ardusim.link.InProcessLink}, which this package may not see.
     *
     * @throws IllegalStateException when the fleet is closed
     */
    public WritableByteChannel connect(int i, Executor executor, Consumer<ByteBuffer> toGcs,
                                       Consumer<String> closedByVehicle) {
        if (closed) {
            throw new IllegalStateException("the fleet is closed");
        }
        return local.connect(vehicles[i], executor, toGcs, closedByVehicle);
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

    /** GCS connections open now, TCP and in process. */
    public int connections() {
        return (net == null ? 0 : net.connectionCount()) + local.connectionCount();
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
            loop.interrupt();
            try {
                loop.join(5000);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
        if (net != null) {
            net.close();
        }
        local.close();
    }

    /** Ports of every vehicle, for printing (-1 each in process). */
    public List<Integer> ports() {
        List<Integer> l = new ArrayList<>(ports.length);
        for (int p : ports) {
            l.add(p);
        }
        return l;
    }
}
