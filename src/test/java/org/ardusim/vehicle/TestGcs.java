package org.ardusim.vehicle;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Predicate;
import org.ardusim.mavlink.MavlinkEncoder;
import org.ardusim.mavlink.MavlinkFrame;
import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MavlinkParser;
import org.ardusim.mavlink.messages.CommandAck;
import org.ardusim.mavlink.messages.CommandLong;
import org.ardusim.mavlink.messages.GlobalPositionInt;
import org.ardusim.mavlink.messages.Heartbeat;
import org.ardusim.mavlink.messages.Statustext;

/**
 * A minimal ground station for tests: one TCP socket to a vehicle, a reader thread that decodes every frame into a
 * log, and waits on that log with deadlines (never sleeps as synchronisation). Sends as system 255, component 190.
 */
final class TestGcs implements AutoCloseable {
    /** A received message with its MAVLink version and sender. */
    record In(MavlinkMessage msg, int version, int sysId) {
    }

    private final Socket socket;
    private final OutputStream out;
    private final Thread reader;
    private final List<In> log = new ArrayList<>();
    private final MavlinkEncoder encoder = new MavlinkEncoder(255, 190);
    private final byte[] buf = new byte[MavlinkFrame.MAX_FRAME_LENGTH];
    private volatile boolean v1;
    private int scanFrom;

    TestGcs(int port) throws IOException {
        socket = new Socket();
        socket.connect(new InetSocketAddress("127.0.0.1", port), 5000);
        socket.setTcpNoDelay(true);
        out = socket.getOutputStream();
        InputStream in = socket.getInputStream();
        MavlinkParser parser = new MavlinkParser(f -> {
            In m = new In(f.decode(), f.version(), f.sysId());
            synchronized (log) {
                log.add(m);
                log.notifyAll();
            }
        });
        reader = new Thread(() -> {
            byte[] b = new byte[8192];
            try {
                int n;
                while ((n = in.read(b)) > 0) {
                    parser.feed(b, 0, n);
                }
            } catch (IOException e) {
                // closed
            }
        }, "test-gcs-reader");
        reader.setDaemon(true);
        reader.start();
    }

    void useV1(boolean on) {
        v1 = on;
    }

    synchronized void send(MavlinkMessage m) throws IOException {
        int n = encoder.encode(m, v1, buf, 0);
        out.write(buf, 0, n);
        out.flush();
    }

    void sendRaw(byte[] b) throws IOException {
        synchronized (this) {
            out.write(b);
            out.flush();
        }
    }

    void command(int cmd, float... p) throws IOException {
        float[] q = new float[7];
        System.arraycopy(p, 0, q, 0, Math.min(7, p.length));
        send(new CommandLong(0, 0, cmd, 0, q[0], q[1], q[2], q[3], q[4], q[5], q[6]));
    }

    /** Sends a COMMAND_LONG and waits for its COMMAND_ACK; returns the result code. */
    int commandAck(int cmd, float... p) throws IOException {
        int from;
        synchronized (log) {
            from = log.size();
            scanFrom = from;
        }
        command(cmd, p);
        int r = next(CommandAck.class, a -> a.command() == cmd, Duration.ofSeconds(10)).result();
        synchronized (log) {
            scanFrom = from; // later waits still see what the command caused (STATUSTEXT comes before the ACK)
        }
        return r;
    }

    /** Forget what was received so far: the next waits look only at newer messages. */
    void mark() {
        synchronized (log) {
            scanFrom = log.size();
        }
    }

    /** The first message of a type matching a predicate after the mark; AssertionError at the deadline. */
    <T extends MavlinkMessage> T next(Class<T> type, Predicate<T> p, Duration timeout) {
        In in = nextIn(type, p, timeout);
        return type.cast(in.msg());
    }

    <T extends MavlinkMessage> In nextIn(Class<T> type, Predicate<T> p, Duration timeout) {
        long deadline = System.nanoTime() + timeout.toNanos();
        synchronized (log) {
            int i = scanFrom;
            while (true) {
                for (; i < log.size(); i++) {
                    In m = log.get(i);
                    if (type.isInstance(m.msg()) && p.test(type.cast(m.msg()))) {
                        scanFrom = i + 1;
                        return m;
                    }
                }
                long left = deadline - System.nanoTime();
                if (left <= 0) {
                    throw new AssertionError("no " + type.getSimpleName() + " as expected within " + timeout
                            + "; last messages: " + tail());
                }
                try {
                    log.wait(Math.max(1, left / 1_000_000));
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    throw new AssertionError("interrupted");
                }
            }
        }
    }

    <T extends MavlinkMessage> T next(Class<T> type, Duration timeout) {
        return next(type, x -> true, timeout);
    }

    /** Waits for telemetry satisfying a condition (scans forward, consuming). */
    GlobalPositionInt awaitPosition(Predicate<GlobalPositionInt> p, Duration timeout) {
        return next(GlobalPositionInt.class, p, timeout);
    }

    Heartbeat awaitHeartbeat(Predicate<Heartbeat> p, Duration timeout) {
        return next(Heartbeat.class, p, timeout);
    }

    Statustext awaitText(String contains, Duration timeout) {
        return next(Statustext.class, s -> s.text().contains(contains), timeout);
    }

    /** All messages of a type received so far (whole log). */
    <T extends MavlinkMessage> List<T> all(Class<T> type) {
        List<T> r = new ArrayList<>();
        synchronized (log) {
            for (In m : log) {
                if (type.isInstance(m.msg())) {
                    r.add(type.cast(m.msg()));
                }
            }
        }
        return r;
    }

    /** Every message received so far, in order of arrival (to check what came before what). */
    List<MavlinkMessage> received() {
        List<MavlinkMessage> r = new ArrayList<>();
        synchronized (log) {
            for (In m : log) {
                r.add(m.msg());
            }
        }
        return r;
    }

    private String tail() {
        StringBuilder b = new StringBuilder();
        for (int i = Math.max(0, log.size() - 6); i < log.size(); i++) {
            b.append(log.get(i).msg()).append("; ");
        }
        return b.toString();
    }

    @Override
    public void close() throws IOException {
        socket.close();
        try {
            reader.join(5000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
