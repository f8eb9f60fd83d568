package org.ardusim.link;

import com.fazecast.jSerialComm.SerialPort;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * A serial port to a flight controller (a Pixhawk's TELEM2 wired to a Raspberry Pi's UART), with jSerialComm.
 * 8 data bits, no parity, one stop bit, no flow control; the baud rate is configurable (57600 by default,
 * ArduPilot's SERIAL2_BAUD = 57).
 *
 * <p>Threads: a reader thread blocks on the port (100 ms read timeout) and posts each chunk of bytes to the
 * link's loop, where the handler runs, as {@link TcpClientLink} does; a writer thread drains a bounded outbound
 * queue (64 KiB) into the port with a 1 s write timeout, so {@link #send} never blocks and a stuck port never
 * blocks anyone forever: bytes that do not fit are dropped and counted. Both threads belong to this link and
 * end in {@link #close()}, which also releases the port.
 *
 * <p>{@link #openPort()} opens the port synchronously and throws {@link SerialPortException} with one line
 * naming the ports that exist when it is missing or busy: a misconfigured port is a set-up error, not a link
 * that comes and goes. A symbolic link (socat's PTY links, {@code /dev/serial0}) is resolved first. Once open, a
 * port that goes away is reopened by its name until it is back (see {@link #readLoop}).
 */
public final class SerialLink implements Link {
    private static final Logger LOG = LoggerFactory.getLogger(SerialLink.class);
    /** The Raspberry Pi's primary UART (GPIO 14/15) once the serial console is disabled. */
    public static final String DEFAULT_PORT = "/dev/ttyAMA0";
    public static final int DEFAULT_BAUD = 57_600;
    private static final int OUT_CAPACITY = 64 * 1024;
    private static final int READ_TIMEOUT_MS = 100;
    private static final int WRITE_TIMEOUT_MS = 1000;
    /** First and longest wait between attempts to reopen a port that went away. */
    static final long REOPEN_FIRST_MS = 200;
    static final long REOPEN_MAX_MS = 2000;

    /** A serial port that cannot be opened: missing, busy, or not a serial device. */
    public static final class SerialPortException extends IOException {
        private static final long serialVersionUID = 1L;

        public SerialPortException(String message) {
            super(message);
        }
    }

    private final EventLoop loop;
    private final String portName;
    private final int baud;
    private final LinkedBlockingQueue<byte[]> outQueue = new LinkedBlockingQueue<>();
    private final AtomicLong queuedBytes = new AtomicLong();
    private final AtomicLong dropped = new AtomicLong();
    private volatile boolean connected;
    private volatile boolean closed;
    private LinkHandler handler;
    private volatile SerialPort port;
    private Thread reader;
    private Thread writer;

    public SerialLink(EventLoop loop, String portName, int baud) {
        if (portName == null || portName.isBlank()) {
            throw new IllegalArgumentException("serial port name is empty");
        }
        if (baud <= 0) {
            throw new IllegalArgumentException("serial baud rate must be positive, got " + baud);
        }
        this.loop = loop;
        this.portName = portName;
        this.baud = baud;
    }

    /**
     * Opens the port now, before any handler: the way to report a missing or busy port up front (the Controller
     * opens its link later, on its loop). {@link #open} then starts the threads on the already-open port.
     *
     * @throws SerialPortException one line: why, and the serial ports that exist
     */
    public synchronized void openPort() throws SerialPortException {
        if (closed) {
            throw new IllegalStateException(describe() + " is closed");
        }
        if (port != null) {
            return;
        }
        String device = resolve(portName);
        if (!Files.exists(Path.of(device))) {
            throw new SerialPortException("serial port " + portName + " does not exist; ports found: "
                    + availablePorts());
        }
        SerialPort p = configured(device);
        if (!p.openPort()) {
            int code = p.getLastErrorCode();
            throw new SerialPortException("serial port " + portName + " cannot be opened (busy, or no permission: "
                    + "is the user in group dialout? error " + code + "); ports found: " + availablePorts());
        }
        port = p;
        LOG.info("{} opened ({} baud, 8N1)", describe(), baud);
    }

    private SerialPort configured(String device) {
        SerialPort p = SerialPort.getCommPort(device);
        p.setComPortParameters(baud, 8, SerialPort.ONE_STOP_BIT, SerialPort.NO_PARITY);
        p.setFlowControl(SerialPort.FLOW_CONTROL_DISABLED);
        p.setComPortTimeouts(SerialPort.TIMEOUT_READ_SEMI_BLOCKING | SerialPort.TIMEOUT_WRITE_BLOCKING,
                READ_TIMEOUT_MS, WRITE_TIMEOUT_MS);
        return p;
    }

    /**
     * Opens the port if {@link #openPort()} has not, and starts the reader and writer threads.
     *
     * @throws UncheckedSerialException wrapping a {@link SerialPortException} when the port cannot be opened
     */
    @Override
    public synchronized void open(LinkHandler h) {
        if (handler != null) {
            throw new IllegalStateException(describe() + " already opened");
        }
        try {
            openPort();
        } catch (SerialPortException e) {
            throw new UncheckedSerialException(e);
        }
        handler = h;
        connected = true;
        loop.execute(() -> {
            if (!closed) {
                try {
                    handler.onConnected();
                } catch (RuntimeException e) {
                    LOG.warn("{}: handler failed on connect", describe(), e);
                }
            }
        });
        reader = new Thread(this::readLoop, "serial-read-" + shortName());
        reader.setDaemon(true);
        writer = new Thread(this::writeLoop, "serial-write-" + shortName());
        writer.setDaemon(true);
        reader.start();
        writer.start();
    }

    /** A symbolic link (socat's PTY links, /dev/serial0 on a Pi) resolved to the device it names. */
    static String resolve(String name) {
        try {
            Path p = Path.of(name);
            if (Files.isSymbolicLink(p)) {
                return p.toRealPath().toString();
            }
        } catch (IOException | RuntimeException e) {
            // keep the name: the existence check reports it
        }
        return name;
    }

    /** The serial ports jSerialComm finds, as one comma-separated line ("none" when there are none). */
    public static String availablePorts() {
        List<String> names = new ArrayList<>();
        try {
            for (SerialPort p : SerialPort.getCommPorts()) {
                names.add(p.getSystemPortPath());
            }
        } catch (RuntimeException | LinkageError e) {
            return "(cannot list: " + e + ")";
        }
        return names.isEmpty() ? "none" : String.join(", ", names);
    }

    private String shortName() {
        return portName.substring(portName.lastIndexOf('/') + 1);
    }

    /**
     * Reads until closed. When the port goes away (a USB flight controller re-plugged, a loose connector that
     * makes the device vanish, a PTY whose other end closed) the link goes down (the Controller fails what was
     * pending with LINK_LOST) and the port is reopened, by the same name, every 0.2 s doubling to 2 s, until it
     * opens or the link is closed; then the link is up again and the Controller reconnects as over TCP.
     */
    private void readLoop() {
        byte[] buf = new byte[4096];
        while (!closed) {
            int n;
            try {
                n = port.readBytes(buf, buf.length);
            } catch (RuntimeException e) {
                n = -1;
            }
            if (closed) {
                return;
            }
            if (n < 0) {
                down("read failed (port gone?); reopening it");
                if (!reopen()) {
                    return;
                }
                continue;
            }
            if (n == 0) {
                continue;
            }
            byte[] chunk = Arrays.copyOf(buf, n);
            loop.execute(() -> deliver(chunk));
        }
    }

    /** Closes the lost port and opens it again (see {@link #readLoop}); false when the link was closed first. */
    private boolean reopen() {
        port.closePort();
        long waitMs = REOPEN_FIRST_MS;
        int attempts = 0;
        while (!closed) {
            try {
                Thread.sleep(waitMs);   // a retry period, not a synchronisation: nothing signals a device's return
            } catch (InterruptedException e) {
                return false;           // close() interrupts
            }
            waitMs = Math.min(REOPEN_MAX_MS, waitMs * 2);
            attempts++;
            String device = resolve(portName);
            if (!Files.exists(Path.of(device))) {
                continue;
            }
            SerialPort p = configured(device);
            if (!p.openPort()) {
                LOG.debug("{}: reopen attempt {} failed (error {})", describe(), attempts, p.getLastErrorCode());
                continue;
            }
            synchronized (this) {
                if (closed) {
                    p.closePort();
                    return false;
                }
                port = p;
                connected = true;
            }
            LOG.warn("{}: reopened after {} attempt(s)", describe(), attempts);
            loop.execute(() -> {
                if (!closed) {
                    try {
                        handler.onConnected();
                    } catch (RuntimeException e) {
                        LOG.warn("{}: handler failed on reconnect", describe(), e);
                    }
                }
            });
            return true;
        }
        return false;
    }

    private void deliver(byte[] chunk) {
        if (closed) {
            return;
        }
        try {
            handler.onBytes(ByteBuffer.wrap(chunk));
        } catch (RuntimeException e) {
            LOG.warn("{}: handler failed on bytes", describe(), e);
        }
    }

    private void writeLoop() {
        try {
            while (!closed) {
                byte[] b = outQueue.poll(200, TimeUnit.MILLISECONDS);
                if (b == null) {
                    continue;
                }
                queuedBytes.addAndGet(-b.length);
                int off = 0;
                while (off < b.length && !closed) {
                    int n = port.writeBytes(b, b.length - off, off);
                    if (n <= 0) {
                        dropped.addAndGet(b.length - off);   // write timeout: the port does not drain
                        break;
                    }
                    off += n;
                }
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private void down(String reason) {
        if (!connected) {
            return;
        }
        connected = false;
        LOG.warn("{}: {}", describe(), reason);
        loop.execute(() -> {
            if (!closed) {
                try {
                    handler.onDisconnected(reason);
                } catch (RuntimeException e) {
                    LOG.warn("{}: handler failed on disconnect", describe(), e);
                }
            }
        });
    }

    @Override
    public boolean send(byte[] data, int off, int len) {
        if (!connected || closed || queuedBytes.get() + len > OUT_CAPACITY) {
            dropped.addAndGet(len);
            return false;
        }
        queuedBytes.addAndGet(len);
        outQueue.add(Arrays.copyOfRange(data, off, off + len));
        return true;
    }

    @Override
    public EventLoop loop() {
        return loop;
    }

    @Override
    public boolean isConnected() {
        return connected && !closed;
    }

    @Override
    public long droppedBytes() {
        return dropped.get();
    }

    @Override
    public String describe() {
        return "serial:" + portName + "@" + baud;
    }

    /** Stops both threads (waiting up to 2 s for them) and releases the port. Idempotent. */
    @Override
    public void close() {
        Thread r;
        Thread w;
        SerialPort p;
        synchronized (this) {
            if (closed) {
                return;
            }
            closed = true;
            connected = false;
            r = reader;
            w = writer;
            p = port;
        }
        if (w != null) {
            w.interrupt();
        }
        if (r != null) {
            r.interrupt();   // leaves a reopen wait at once; a blocking read ends within its timeout
        }
        join(w);
        join(r);   // ends within one read timeout
        p = port;  // the reader may have reopened it meanwhile
        if (p != null) {
            p.closePort();
        }
        outQueue.clear();
    }

    private static void join(Thread t) {
        if (t == null || t == Thread.currentThread()) {
            return;
        }
        try {
            t.join(2000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** Unchecked carrier of a {@link SerialPortException} through {@link Link#open}. */
    public static final class UncheckedSerialException extends RuntimeException {
        private static final long serialVersionUID = 1L;

        public UncheckedSerialException(SerialPortException cause) {
            super(cause.getMessage(), cause);
        }
    }
}
