package org.ardusim.bench;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.net.InetSocketAddress;
import java.nio.ByteBuffer;
import java.nio.channels.SelectionKey;
import java.nio.channels.Selector;
import java.nio.channels.SocketChannel;
import java.nio.file.Files;
import java.nio.file.Paths;
import java.util.Locale;
import java.util.concurrent.atomic.AtomicLong;
import org.ardusim.mavlink.CopterMode;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mavlink.MavFrame;
import org.ardusim.mavlink.MavlinkEncoder;
import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MavlinkParser;
import org.ardusim.mavlink.messages.CommandLong;
import org.ardusim.mavlink.messages.GlobalPositionInt;
import org.ardusim.mavlink.messages.Heartbeat;
import org.ardusim.mavlink.messages.SetPositionTargetGlobalInt;
import org.ardusim.vehicle.Fleet;
import org.ardusim.vehicle.FleetConfig;
import org.ardusim.vehicle.Home;
import org.ardusim.vehicle.LoopStats;
import org.ardusim.vehicle.VehicleSnapshot;

/**
 * Fleet benchmark: N vehicles (default 1000) in this JVM at speed-up 1, each with a connected TCP client (one
 * client selector thread in the same JVM, counted in the CPU figure) that asks for GLOBAL_POSITION_INT at 4 Hz
 * (HEARTBEAT flows at 1 Hz); half of them take off and fly a long GUIDED leg. After a warm-up it measures the
 * physics rate, worst step overrun, CPU (process CPU time / wall), RSS and the telemetry actually received.
 *
 * <pre>java ... org.ardusim.bench.VehicleFleetBench [count] [measureSeconds] [basePort]</pre>
 */
public final class VehicleFleetBench {
    public static void main(String[] args) throws Exception {
        int n = args.length > 0 ? Integer.parseInt(args[0]) : 1000;
        int measureS = args.length > 1 ? Integer.parseInt(args[1]) : 30;
        int basePort = args.length > 2 ? Integer.parseInt(args[2]) : 20000;
        long t0 = System.nanoTime();
        FleetConfig cfg = FleetConfig.of(n).withBasePort(basePort)
                .withHomes(FleetConfig.line(Home.DEFAULT, n, 10)).withGpsLockDelayS(2);
        try (Fleet fleet = Fleet.start(cfg)) {
            double startMs = (System.nanoTime() - t0) / 1e6;
            Clients clients = new Clients(fleet, n);
            double connectedMs = (System.nanoTime() - t0) / 1e6;
            System.out.printf(Locale.ROOT, "started %d vehicles in %.0f ms (bind %.0f ms); %d clients connected at %.0f ms%n",
                    n, startMs, fleet.startupMs(), n, connectedMs);
            for (int i = 0; i < n; i++) {
                clients.send(i, new CommandLong(Fleet.sysIdOf(i), 1, MavCmd.SET_MESSAGE_INTERVAL, 0, GlobalPositionInt.ID, 250_000,
                        0, 0, 0, 0, 0));
            }
            Thread.sleep(2500); // GPS lock after 2 s of simulated time
            for (int i = 0; i < n; i += 2) {
                clients.send(i, new CommandLong(Fleet.sysIdOf(i), 1, MavCmd.DO_SET_MODE, 0, 1, CopterMode.GUIDED.number(), 0, 0, 0, 0, 0));
                clients.send(i, new CommandLong(Fleet.sysIdOf(i), 1, MavCmd.COMPONENT_ARM_DISARM, 0, 1, 0, 0, 0, 0, 0, 0));
                clients.send(i, new CommandLong(Fleet.sysIdOf(i), 1, MavCmd.NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 0, 20));
            }
            Thread.sleep(12_000);
            for (int i = 0; i < n; i += 2) {
                Home h = cfg.homes().get(i).offset(3000, 0);
                clients.send(i, new SetPositionTargetGlobalInt(0, Fleet.sysIdOf(i), 1, MavFrame.GLOBAL_RELATIVE_ALT_INT,
                        0b110111111000, (int) Math.round(h.latDeg() * 1e7), (int) Math.round(h.lonDeg() * 1e7), 20,
                        0, 0, 0, 0, 0, 0, 0, 0));
            }
            Thread.sleep(5_000);
            // measure
            fleet.resetStats();
            long gpi0 = clients.gpi.get();
            long hb0 = clients.hb.get();
            long cpu0 = cpuNanos();
            long w0 = System.nanoTime();
            Thread.sleep(measureS * 1000L);
            long w1 = System.nanoTime();
            long cpu1 = cpuNanos();
            LoopStats st = fleet.stats();
            double wall = (w1 - w0) / 1e9;
            int flying = 0;
            for (int i = 0; i < n; i++) {
                VehicleSnapshot s = fleet.snapshot(i);
                if (s.armed() && s.altRelM() > 15 && Math.hypot(s.vxMps(), s.vyMps()) > 5) {
                    flying++;
                }
            }
            if (Boolean.getBoolean("bench.debug")) {
                java.util.Map<String, Integer> states = new java.util.TreeMap<>();
                for (int i = 0; i < n; i++) {
                    states.merge(fleet.snapshot(i).state() + (i % 2 == 0 ? " (even)" : " (odd)"), 1, Integer::sum);
                }
                System.out.println(states);
            }
            System.out.printf(Locale.ROOT, "vehicles %d, flying %d, links %d, measured %.1f s%n", n, flying,
                    fleet.connections(), wall);
            System.out.printf(Locale.ROOT, "physics: %.1f steps/s (target %.0f), mean step %.0f us, worst overrun %.1f ms, late steps %d%n",
                    st.achievedRateHz(), cfg.rateHz(), st.meanStepUs(), st.worstOverrunMs(), st.lateSteps());
            System.out.printf(Locale.ROOT, "telemetry received: GLOBAL_POSITION_INT %.0f/s (expected %d), HEARTBEAT %.0f/s (expected %d)%n",
                    (clients.gpi.get() - gpi0) / wall, 4 * n, (clients.hb.get() - hb0) / wall, n);
            System.out.printf(Locale.ROOT, "CPU %.2f cores (process CPU time / wall, clients included), RSS %s%n",
                    (cpu1 - cpu0) / 1e9 / wall, rss());
            clients.close();
        }
    }

    private static long cpuNanos() {
        return ((com.sun.management.OperatingSystemMXBean) ManagementFactory.getOperatingSystemMXBean()).getProcessCpuTime();
    }

    private static String rss() {
        try {
            for (String l : Files.readAllLines(Paths.get("/proc/self/status"))) {
                if (l.startsWith("VmRSS:")) {
                    return l.substring(6).trim();
                }
            }
        } catch (IOException e) {
            // not Linux
        }
        return "?";
    }

    /** One selector thread reading every client socket and counting what arrives. */
    private static final class Clients implements AutoCloseable {
        final AtomicLong gpi = new AtomicLong();
        final AtomicLong hb = new AtomicLong();
        private final SocketChannel[] ch;
        private final Selector sel = Selector.open();
        private final Thread thread;
        private final MavlinkEncoder enc = new MavlinkEncoder(255, 190);
        private final byte[] buf = new byte[280];
        private volatile boolean running = true;

        Clients(Fleet f, int n) throws IOException {
            ch = new SocketChannel[n];
            for (int i = 0; i < n; i++) {
                SocketChannel c = SocketChannel.open(new InetSocketAddress("127.0.0.1", f.port(i)));
                c.configureBlocking(false);
                MavlinkParser p = new MavlinkParser(fr -> {
                    if (fr.msgId() == GlobalPositionInt.ID) {
                        gpi.incrementAndGet();
                    } else if (fr.msgId() == Heartbeat.ID) {
                        hb.incrementAndGet();
                    }
                });
                c.register(sel, SelectionKey.OP_READ, p);
                ch[i] = c;
            }
            thread = new Thread(this::loop, "bench-clients");
            thread.start();
        }

        private void loop() {
            ByteBuffer b = ByteBuffer.allocateDirect(64 * 1024);
            try {
                while (running) {
                    sel.select(200);
                    for (SelectionKey k : sel.selectedKeys()) {
                        b.clear();
                        int r = ((SocketChannel) k.channel()).read(b);
                        if (r > 0) {
                            b.flip();
                            ((MavlinkParser) k.attachment()).feed(b);
                        } else if (r < 0) {
                            k.cancel();
                        }
                    }
                    sel.selectedKeys().clear();
                }
            } catch (IOException | java.nio.channels.ClosedSelectorException e) {
                // closing
            }
        }

        synchronized void send(int i, MavlinkMessage m) throws IOException {
            int len = enc.encode(m, false, buf, 0);
            ByteBuffer bb = ByteBuffer.wrap(buf, 0, len);
            while (bb.hasRemaining()) {
                ch[i].write(bb);
            }
        }

        @Override
        public void close() throws Exception {
            running = false;
            sel.wakeup();
            thread.join(5000);
            for (SocketChannel c : ch) {
                c.close();
            }
            sel.close();
        }
    }
}
