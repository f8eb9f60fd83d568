package org.ardusim.experiment;

import java.io.IOException;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.OptionalInt;
import org.ardusim.sitl.SitlCommandLine;
import org.ardusim.sitl.SitlOptions;

/**
 * Where a fleet's flight controllers listen, and the rule of the roles that own their vehicles ({@code run},
 * {@code batch}, {@code gui}) when those ports are busy. UAV i's ports lie at {@code base + 10·i} onwards
 * ({@link Layout}): an embedded vehicle's one TCP port {@code base + 10·i}; SITL instance i's TCP
 * {@code base + 10·i} (SERIAL0) and the two after it (SERIAL1/2) and its UDP RC input {@code base + 10·i + 5}
 * ({@link SitlCommandLine}). The <em>block</em> of {@code count} UAVs at a base is every such port of UAVs
 * 0..count−1, {@code 10·count} ports wide.
 *
 * <p>The rule ({@link #firstFreeBlock}): the block at the configured base when all its ports are free, else the
 * next block, {@code base + 10·count}, then {@code base + 20·count}, … — the first whose every port is free
 * now, up to port 65535. Blocks never overlap the first choice, so a second ArduSim run, a SITL or a ground
 * station holding one port of the default block is stepped over whole, and two runs side by side land on
 * predictable blocks. A pinned base (the {@code --base-port} flag, the {@code vehicles} role) is not searched:
 * a busy port there is the error it always was. Checked by binding each port on the loopback address and
 * closing it: another program may still take a port between the check and the vehicles' own bind (the run then
 * fails naming the port, or, for the embedded fleet, searches once more from the next block).
 *
 * <p>Within one JVM there is no such race: runs that choose at the same time ({@code batch --jobs K}) go through
 * {@link #claimFirstFreeBlock}, which chooses and claims a block in one step; a claimed block counts as busy to
 * every other choice until its run has bound its ports and closed the {@link Claim} (from then on the bound
 * sockets themselves keep the block busy).
 */
public final class PortBlocks {
    /** Ports a UAV's flight controller binds are TCP or UDP. */
    public enum Kind { TCP, UDP }

    /** One port: its kind and number. */
    public record Port(Kind kind, int number) {
        @Override
        public String toString() {
            return kind == Kind.TCP ? String.valueOf(number) : number + "/udp";
        }
    }

    /** Whether a port can be bound now. */
    @FunctionalInterface
    public interface Probe {
        boolean free(Port port);
    }

    /** Which ports UAV i of a fleet at a base binds: the backend's port plan. */
    public enum Layout {
        /** An embedded vehicle: TCP {@code base + 10·i}. */
        EMBEDDED(0),
        /** A SITL instance: TCP {@code base + 10·i} and the two after it, UDP RC input (SitlCommandLine's plan). */
        SITL(5);

        private final int span;

        Layout(int span) {
            this.span = span;
        }

        /** Every port UAV {@code uav} of a fleet at {@code base} binds. */
        public List<Port> of(int base, int uav) {
            if (this == EMBEDDED) {
                return List.of(new Port(Kind.TCP, base + 10 * uav));
            }
            SitlOptions o = SitlOptions.of(Path.of("arducopter"), uav + 1).withBasePort(base);
            List<Port> ports = new ArrayList<>();
            for (int p : SitlCommandLine.portsOf(o, uav)) {
                ports.add(new Port(Kind.TCP, p));
            }
            ports.add(new Port(Kind.UDP, SitlCommandLine.rcinPort(o, uav)));
            return List.copyOf(ports);
        }

        /** The highest port above {@code base + 10·i} UAV i binds. */
        public int span() {
            return span;
        }
    }

    /** Binds the port on the loopback address and closes it at once (what the vehicles bind). */
    public static final Probe LOOPBACK = port -> {
        InetAddress lo = InetAddress.getLoopbackAddress();
        try {
            if (port.kind() == Kind.TCP) {
                try (ServerSocket s = new ServerSocket(port.number(), 1, lo)) {
                    return s.getLocalPort() == port.number();
                }
            }
            try (DatagramSocket s = new DatagramSocket(new InetSocketAddress(lo, port.number()))) {
                return s.getLocalPort() == port.number();
            }
        } catch (IOException e) {
            return false;
        }
    };

    /**
     * The block chosen for a fleet.
     *
     * @param basePort the chosen base (UAV i on {@code basePort + 10·i})
     * @param count    UAVs in the fleet
     * @param busy     the first busy port of the first choice, when the fleet had to move off it
     */
    public record Choice(int basePort, int count, Optional<Port> busy) {
        /** Whether the fleet moved off the block it was configured on. */
        public boolean moved() {
            return busy.isPresent();
        }

        /**
         * The one line saying so: {@code port 5760 busy: vehicles on 5800, 5810, …, 5890} (every port listed up
         * to three vehicles); empty when the fleet did not move.
         */
        public Optional<String> notice() {
            return busy.map(p -> "port " + p.number() + " busy: " + (count == 1 ? "vehicle on " : "vehicles on ")
                    + portsText(basePort, count));
        }
    }

    /**
     * A block chosen by a run of this JVM that has not bound its ports yet: busy to every other
     * {@link #claimFirstFreeBlock}. Close it once the vehicles have bound their ports (or failed to).
     */
    public static final class Claim implements AutoCloseable {
        private final Choice choice;
        private final int first;
        private final int last;

        private Claim(Choice choice, int first, int last) {
            this.choice = choice;
            this.first = first;
            this.last = last;
        }

        /** The block claimed. */
        public Choice choice() {
            return choice;
        }

        /** Gives the block back; idempotent. */
        @Override
        public void close() {
            synchronized (CLAIMS) {
                CLAIMS.remove(this);
            }
        }

        private boolean overlaps(int from, int to) {
            return from <= last && first <= to;
        }
    }

    /** The blocks claimed now in this JVM (ports are the process's, so this one registry is too). */
    private static final List<Claim> CLAIMS = new ArrayList<>();

    private PortBlocks() {
    }

    /** {@code 5800}, {@code 5800, 5810}, {@code 5800, 5810, 5820}, {@code 5800, 5810, …, 5890}. */
    static String portsText(int base, int count) {
        if (count <= 3) {
            List<String> all = new ArrayList<>();
            for (int i = 0; i < count; i++) {
                all.add(String.valueOf(base + 10 * i));
            }
            return String.join(", ", all);
        }
        return String.format(Locale.ROOT, "%d, %d, …, %d", base, base + 10, base + 10 * (count - 1));
    }

    /** The first busy port of the block at {@code base}, if any. */
    public static Optional<Port> firstBusy(int base, int count, Layout layout, Probe probe) {
        for (int i = 0; i < count; i++) {
            for (Port p : layout.of(base, i)) {
                if (!probe.free(p)) {
                    return Optional.of(p);
                }
            }
        }
        return Optional.empty();
    }

    /** Whether the block of {@code count} UAVs at {@code base} ends at or below port 65535. */
    public static boolean fits(int base, int count, Layout layout) {
        return base >= 1 && base + 10L * (count - 1) + layout.span() <= 65535;
    }

    /**
     * The rule: the block at {@code from} when it is free, else the first free block of {@code base + k·10·count},
     * k = 1, 2, …; empty when none fits below 65536.
     */
    public static Optional<Choice> firstFreeBlock(int from, int count, Layout layout, Probe probe) {
        if (count < 1) {
            throw new IllegalArgumentException("count must be at least 1: " + count);
        }
        Optional<Port> firstBusy = Optional.empty();
        for (long base = from; fits((int) Math.min(base, Integer.MAX_VALUE), count, layout); base += 10L * count) {
            Optional<Port> busy = firstBusy((int) base, count, layout, probe);
            if (busy.isEmpty()) {
                return Optional.of(new Choice((int) base, count, firstBusy));
            }
            if (firstBusy.isEmpty()) {
                firstBusy = busy;
            }
        }
        return Optional.empty();
    }

    /**
     * {@link #firstFreeBlock}, skipping every block claimed in this JVM (as busy), and claims the block chosen, all
     * in one step: two runs choosing at once never get the same or overlapping blocks. Empty when none fits.
     */
    public static Optional<Claim> claimFirstFreeBlock(int from, int count, Layout layout, Probe probe) {
        synchronized (CLAIMS) {
            Probe notClaimed = port -> {
                for (Claim c : CLAIMS) {
                    if (c.overlaps(port.number(), port.number())) {
                        return false;
                    }
                }
                return probe.free(port);
            };
            Optional<Choice> choice = firstFreeBlock(from, count, layout, notClaimed);
            if (choice.isEmpty()) {
                return Optional.empty();
            }
            int base = choice.get().basePort();
            Claim claim = new Claim(choice.get(), base, base + 10 * (count - 1) + layout.span());
            CLAIMS.add(claim);
            return Optional.of(claim);
        }
    }

    /** The base after a block that turned out busy when the fleet bound it: where the search goes on. */
    public static OptionalInt nextBase(int base, int count, Layout layout) {
        long next = base + 10L * count;
        return next <= Integer.MAX_VALUE && fits((int) next, count, layout) ? OptionalInt.of((int) next)
                : OptionalInt.empty();
    }
}
