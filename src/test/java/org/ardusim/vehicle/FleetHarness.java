package org.ardusim.vehicle;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.stream.Collectors;
import org.ardusim.mavlink.CopterMode;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mavlink.MavDataStream;
import org.ardusim.mavlink.MavModeFlag;
import org.ardusim.mavlink.MavResult;
import org.ardusim.mavlink.messages.GlobalPositionInt;
import org.ardusim.mavlink.messages.RequestDataStream;
import org.ardusim.time.ExperimentClock;

/** Starts fleets on ephemeral ports, opens test GCS links, and checks that nothing is left running afterwards. */
final class FleetHarness implements AutoCloseable {
    static final Duration T = Duration.ofSeconds(20);
    /** The default home (Home.DEFAULT), for the local-metre helpers below. */
    static final double LAT = 39.482;
    static final double LON = -0.346;

    private final Set<String> threadsBefore = threadNames();
    private final List<AutoCloseable> open = new ArrayList<>();
    Fleet fleet;
    /** The clock of the last fleet started. */
    ExperimentClock clock;

    Fleet start(int count, double speedup) throws IOException {
        return start(count, speedup, 0.5);
    }

    /** A fleet whose vehicles become ready to arm {@code readyDelayS} (vehicle time) after boot. */
    Fleet start(int count, double speedup, double readyDelayS) throws IOException {
        clock = ExperimentClock.scaled(speedup);
        fleet = Fleet.start(FleetConfig.of(count).withBasePort(0).withGpsLockDelayS(readyDelayS), clock);
        open.add(fleet);
        return fleet;
    }

    TestGcs gcs(int vehicle) throws IOException {
        TestGcs g = new TestGcs(fleet.port(vehicle));
        open.add(0, g);
        return g;
    }

    static Set<String> threadNames() {
        return Thread.getAllStackTraces().keySet().stream().filter(Thread::isAlive).map(Thread::getName)
                .filter(n -> n.startsWith("ardusim-") || n.startsWith("test-gcs")).collect(Collectors.toSet());
    }

    static int latE7(double north) {
        return (int) Math.round((LAT + Math.toDegrees(north / 6378137.0)) * 1e7);
    }

    static int lonE7(double east) {
        return (int) Math.round((LON + Math.toDegrees(east / (6378137.0 * Math.cos(Math.toRadians(LAT))))) * 1e7);
    }

    static double northOf(GlobalPositionInt p) {
        return Math.toRadians(p.lat() / 1e7 - LAT) * 6378137.0;
    }

    static double eastOf(GlobalPositionInt p) {
        return Math.toRadians(p.lon() / 1e7 - LON) * 6378137.0 * Math.cos(Math.toRadians(LAT));
    }

    /** Streams everything at {@code hz}. */
    static void streams(TestGcs g, int hz) throws IOException {
        g.send(new RequestDataStream(1, 1, MavDataStream.ALL, hz, 1));
    }

    static void setMode(TestGcs g, CopterMode m) throws IOException {
        assertThat(g.commandAck(MavCmd.DO_SET_MODE, MavModeFlag.CUSTOM_MODE_ENABLED, m.number()))
                .as("mode change to " + m).isEqualTo(MavResult.ACCEPTED);
        g.awaitHeartbeat(h -> h.customMode() == m.number(), T);
    }

    /** GUIDED, arm (retrying until GPS lock), take off to {@code alt} and wait until there. */
    static void takeoff(TestGcs g, double alt) throws IOException {
        long deadline = System.nanoTime() + T.toNanos();
        // GUIDED needs a position: retry until the simulated GPS has locked
        while (g.commandAck(MavCmd.DO_SET_MODE, MavModeFlag.CUSTOM_MODE_ENABLED, CopterMode.GUIDED.number())
                != MavResult.ACCEPTED) {
            assertThat(System.nanoTime()).as("GUIDED accepted before the deadline").isLessThan(deadline);
        }
        while (g.commandAck(MavCmd.COMPONENT_ARM_DISARM, 1) != MavResult.ACCEPTED) {
            assertThat(System.nanoTime()).as("arming before the deadline").isLessThan(deadline);
        }
        assertThat(g.commandAck(MavCmd.NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, (float) alt)).isEqualTo(MavResult.ACCEPTED);
        streams(g, 10);
        g.awaitPosition(p -> p.relativeAlt() >= alt * 1000 * 0.97, T);
    }

    @Override
    public void close() throws Exception {
        for (AutoCloseable c : open) {
            c.close();
        }
        open.clear();
        long deadline = System.nanoTime() + 5_000_000_000L;
        Set<String> leaked;
        do {
            leaked = threadNames();
            leaked.removeAll(threadsBefore);
            if (leaked.isEmpty()) {
                break;
            }
            Thread.onSpinWait();
        } while (System.nanoTime() < deadline);
        assertThat(leaked).as("threads left running after close").isEmpty();
    }
}
