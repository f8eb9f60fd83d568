package org.ardusim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import org.ardusim.copter.Controller;
import org.ardusim.copter.ControllerConfig;
import org.ardusim.copter.CopterListener;
import org.ardusim.link.NioLoop;
import org.ardusim.link.TcpClientLink;
import org.ardusim.time.ExperimentClock;
import org.ardusim.vehicle.Fleet;
import org.ardusim.vehicle.FleetConfig;
import org.ardusim.vehicle.Home;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/** A link lost while the vehicles boot is waited out, as long as it comes back within the timeout. */
class ReadinessWaitTest {
    /** A TCP relay on loopback that can hold back everything the vehicle sends (as a starved loop would). */
    private static final class StallingRelay implements AutoCloseable {
        private final ServerSocket server = new ServerSocket(0, 1, InetAddress.getLoopbackAddress());
        private final Object gate = new Object();
        private volatile boolean stalled;
        private volatile Socket client;
        private volatile Socket upstream;
        private final Thread acceptor;

        StallingRelay(int vehiclePort) throws IOException {
            acceptor = new Thread(() -> {
                try {
                    client = server.accept();
                    upstream = new Socket(InetAddress.getLoopbackAddress(), vehiclePort);
                    pump(client.getInputStream(), upstream.getOutputStream(), false);
                    pump(upstream.getInputStream(), client.getOutputStream(), true);
                } catch (IOException e) {
                    // closed by the test
                }
            }, "test-relay");
            acceptor.setDaemon(true);
            acceptor.start();
        }

        int port() {
            return server.getLocalPort();
        }

        void stall(boolean on) {
            synchronized (gate) {
                stalled = on;
                gate.notifyAll();
            }
        }

        private void pump(InputStream in, OutputStream out, boolean fromVehicle) {
            Thread t = new Thread(() -> {
                byte[] buf = new byte[8192];
                try {
                    int n;
                    while ((n = in.read(buf)) >= 0) {
                        if (fromVehicle) {
                            synchronized (gate) {
                                while (stalled) {
                                    gate.wait();
                                }
                            }
                        }
                        out.write(buf, 0, n);
                    }
                } catch (IOException | InterruptedException e) {
                    // closed by the test
                }
            }, "test-relay-pump");
            t.setDaemon(true);
            t.start();
        }

        @Override
        public void close() throws Exception {
            stall(false);
            server.close();
            for (Socket s : new Socket[] {client, upstream}) {
                if (s != null) {
                    s.close();
                }
            }
            acceptor.join(5000);
        }
    }

    @Test
    @Timeout(60)
    void aLinkLostWhileBootingAndRegainedDoesNotFailTheWait() throws Exception {
        // GPS fix after 6 s: the vehicle is not ready while its heartbeats are held back for more than 3 s
        FleetConfig fc = new FleetConfig(1, "127.0.0.1", 0, List.of(Home.DEFAULT), 100, false, 6.0, 1);
        ExperimentClock clock = ExperimentClock.wall();
        try (Fleet fleet = Fleet.start(fc, clock);
                StallingRelay relay = new StallingRelay(fleet.port(0));
                NioLoop loop = new NioLoop("test-link", clock);
                Controller c = new Controller(TcpClientLink.localhost(loop, relay.port()), ControllerConfig.defaults(0))) {
            CountDownLatch lost = new CountDownLatch(1);
            AtomicInteger losses = new AtomicInteger();
            c.addListener(new CopterListener() {
                @Override
                public void onLinkLost(int uavId, String reason) {
                    losses.incrementAndGet();
                    lost.countDown();
                }
            });
            c.start();
            assertThat(c.awaitLinkUp(Duration.ofSeconds(20))).isTrue();
            relay.stall(true);
            ReadinessWait wait = new ReadinessWait(clock, List.of(c), true, Duration.ofSeconds(40), new CountDownLatch(1),
                    p -> { });
            Thread releaser = new Thread(() -> {
                try {
                    if (lost.await(20, TimeUnit.SECONDS)) {
                        relay.stall(false);
                    }
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }, "test-releaser");
            releaser.start();
            double waited = wait.await();
            releaser.join();
            assertThat(losses.get()).as("the link was lost meanwhile").isGreaterThanOrEqualTo(1);
            assertThat(waited).isPositive();
            assertThat(c.telemetry().readyToArm()).isTrue();
        }
    }
}
