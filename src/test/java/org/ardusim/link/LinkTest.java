package org.ardusim.link;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import org.ardusim.time.ExperimentClock;
import org.ardusim.time.ManualClock;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

@Timeout(value = 30, unit = TimeUnit.SECONDS)
class LinkTest {

    /** Records events; futures complete when they happen (no polling). */
    static final class Recorder implements LinkHandler {
        final LinkedBlockingQueue<String> events = new LinkedBlockingQueue<>();
        final StringBuilder bytes = new StringBuilder();

        @Override
        public void onConnected() {
            events.add("connected");
        }

        @Override
        public void onBytes(ByteBuffer data) {
            byte[] b = new byte[data.remaining()];
            data.get(b);
            bytes.append(new String(b, StandardCharsets.US_ASCII));
            events.add("bytes " + new String(b, StandardCharsets.US_ASCII));
        }

        @Override
        public void onDisconnected(String reason) {
            events.add("disconnected");
        }

        String next() throws InterruptedException {
            String e = events.poll(10, TimeUnit.SECONDS);
            assertThat(e).as("an event within 10 s").isNotNull();
            return e;
        }
    }

    @Test
    void manualLoopFiresTimersInDeadlineOrderAtTheirOwnInstants() {
        ManualLoop loop = new ManualLoop();
        List<String> log = new ArrayList<>();
        loop.schedule(() -> log.add("b@" + loop.nanoTime() / 1_000_000), 200_000_000);
        loop.schedule(() -> log.add("a@" + loop.nanoTime() / 1_000_000), 100_000_000);
        Cancellable c = loop.schedule(() -> log.add("never"), 150_000_000);
        c.cancel();
        loop.execute(() -> log.add("task"));
        loop.advanceMillis(250);
        assertThat(log).containsExactly("task", "a@100", "b@200");
        assertThat(loop.pendingTimers()).isZero();
    }

    @Test
    void inMemoryPairDeliversBothWaysAndReportsCuts() {
        ManualLoop loop = new ManualLoop();
        InMemoryLink.Pair p = InMemoryLink.pair(loop);
        Recorder a = new Recorder();
        Recorder b = new Recorder();
        p.a().open(a);
        p.b().open(b);
        loop.runPending();
        assertThat(p.a().isConnected()).isTrue();
        p.a().send("hello".getBytes(StandardCharsets.US_ASCII), 0, 5);
        p.b().send("hi".getBytes(StandardCharsets.US_ASCII), 0, 2);
        loop.runPending();
        assertThat(b.bytes).hasToString("hello");
        assertThat(a.bytes).hasToString("hi");
        p.a().cut();
        loop.runPending();
        assertThat(p.a().send(new byte[3], 0, 3)).isFalse();
        assertThat(p.a().droppedBytes()).isEqualTo(3);
        assertThat(a.events).contains("disconnected");
        assertThat(b.events).contains("disconnected");
        p.a().restore();
        loop.runPending();
        assertThat(p.b().isConnected()).isTrue();
    }

    @Test
    void nioLoopRunsTasksAndTimersOnItsThread() throws Exception {
        try (NioLoop loop = new NioLoop("test-nio")) {
            CompletableFuture<Boolean> inLoop = new CompletableFuture<>();
            loop.execute(() -> inLoop.complete(loop.inLoop()));
            assertThat(inLoop.get(5, TimeUnit.SECONDS)).isTrue();
            CompletableFuture<String> timer = new CompletableFuture<>();
            loop.schedule(() -> timer.complete(Thread.currentThread().getName()), 20_000_000);
            assertThat(timer.get(5, TimeUnit.SECONDS)).isEqualTo("test-nio");
            assertThat(loop.inLoop()).isFalse();
        }
    }

    @Test
    void nioLoopTimersRunOnTheExperimentClockItIsGiven() throws Exception {
        ExperimentClock clock = ExperimentClock.scaled(10);
        try (NioLoop loop = new NioLoop("test-nio-clock", clock)) {
            assertThat(loop.clock()).isSameAs(clock);
            long wall0 = System.nanoTime();
            long due = loop.nanoTime() + 1_000_000_000L;
            CompletableFuture<Long> firedAt = new CompletableFuture<>();
            loop.schedule(() -> firedAt.complete(clock.nanoTime()), 1_000_000_000L);
            assertThat(firedAt.get(10, TimeUnit.SECONDS)).as("1 s of experiment time later")
                    .isGreaterThanOrEqualTo(due);
            assertThat(System.nanoTime() - wall0).as("1 s at ×10: at least 0.1 s of wall time")
                    .isGreaterThanOrEqualTo(100_000_000L);
        }
        assertThatThrownBy(() -> new NioLoop("test-nio-manual", new ManualClock()))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("MANUAL");
    }

    @Test
    void manualLoopTimeIsItsManualClocks() {
        ManualLoop loop = new ManualLoop();
        loop.advanceMillis(250);
        assertThat(loop.clock().nanoTime()).isEqualTo(250_000_000L).isEqualTo(loop.nanoTime());
    }

    @Test
    void tcpLinkExchangesBytesAndReconnectsWhenTheServerComesBack() throws Exception {
        int port;
        Recorder r = new Recorder();
        try (NioLoop loop = new NioLoop("test-tcp")) {
            TcpClientLink link;
            try (ServerSocket server = new ServerSocket()) {
                server.setReuseAddress(true);
                server.bind(new InetSocketAddress("127.0.0.1", 0));
                port = server.getLocalPort();
                link = TcpClientLink.localhost(loop, port);
                link.open(r);
                try (Socket s = server.accept()) {
                    assertThat(r.next()).isEqualTo("connected");
                    assertThat(link.isConnected()).isTrue();
                    OutputStream out = s.getOutputStream();
                    out.write("ping".getBytes(StandardCharsets.US_ASCII));
                    out.flush();
                    assertThat(r.next()).isEqualTo("bytes ping");
                    link.send("pong".getBytes(StandardCharsets.US_ASCII), 0, 4);
                    InputStream in = s.getInputStream();
                    byte[] got = in.readNBytes(4);
                    assertThat(new String(got, StandardCharsets.US_ASCII)).isEqualTo("pong");
                }
                assertThat(r.next()).isEqualTo("disconnected");
                assertThat(link.isConnected()).isFalse();
                // the same listening socket accepts the reconnection
                try (Socket s2 = server.accept()) {
                    assertThat(s2.isConnected()).isTrue();
                    assertThat(r.next()).isEqualTo("connected");
                    assertThat(link.connectCount()).isGreaterThanOrEqualTo(2);
                }
            }
            link.close();
            CompletableFuture<Integer> channels = new CompletableFuture<>();
            loop.execute(() -> loop.execute(() -> channels.complete(loop.registeredChannels())));
            assertThat(channels.get(5, TimeUnit.SECONDS)).isLessThanOrEqualTo(1);
        }
    }

    @Test
    void sendWhileDownIsDroppedAndCounted() throws Exception {
        int freePort;
        try (ServerSocket probe = new ServerSocket(0, 1, java.net.InetAddress.getLoopbackAddress())) {
            freePort = probe.getLocalPort();
        }
        try (NioLoop loop = new NioLoop("test-down")) {
            TcpClientLink link = TcpClientLink.localhost(loop, freePort);
            link.open(new Recorder());
            CompletableFuture<Boolean> sent = new CompletableFuture<>();
            loop.execute(() -> sent.complete(link.send(new byte[10], 0, 10)));
            assertThat(sent.get(5, TimeUnit.SECONDS)).isFalse();
            assertThat(link.droppedBytes()).isEqualTo(10);
            assertThat(link.describe()).isEqualTo("tcp:127.0.0.1:" + freePort);
            link.close();
        }
    }
}
