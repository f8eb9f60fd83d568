package org.ardusim.link;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Path;
import java.time.Duration;
import java.util.concurrent.TimeUnit;
import org.ardusim.copter.Controller;
import org.ardusim.copter.ControllerConfig;
import org.ardusim.copter.ControllerState;
import org.ardusim.copter.ParamResult;
import org.ardusim.experiment.realuav.PtyBridge;
import org.ardusim.vehicle.Fleet;
import org.ardusim.vehicle.FleetConfig;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

@Timeout(value = 60, unit = TimeUnit.SECONDS)
class SerialLinkTest {
    @TempDir
    Path dir;

    @Test
    void controllerOverAPtyHearsTheHeartbeatAndGetsAnswers() throws Exception {
        PtyBridge.requireSocat();
        try (Fleet fleet = Fleet.start(FleetConfig.of(1).withBasePort(0).withGpsLockDelayS(0));
             PtyBridge pty = PtyBridge.toTcp(dir, "ttyV0", fleet.port(0));
             NioLoop loop = new NioLoop("serial-test-loop")) {
            SerialLink link = new SerialLink(loop, pty.path().toString(), 57_600);
            link.openPort();
            try (Controller c = new Controller(link, ControllerConfig.defaults(0)).start()) {
                assertThat(c.awaitReady(Duration.ofSeconds(20))).as("heartbeat and position over the PTY").isTrue();
                assertThat(c.telemetry().linkUp()).isTrue();
                assertThat(link.isConnected()).isTrue();
                ParamResult speed = c.getParam("WPNAV_SPEED");
                assertThat(speed.ok()).as("%s", speed).isTrue();
                assertThat(c.setParam("WPNAV_SPEED", 750).ok()).isTrue();
                assertThat(c.getParam("WPNAV_SPEED").value()).isEqualTo(750.0);
            }
            assertThat(link.isConnected()).isFalse();
            link.close();   // idempotent
        }
        assertThat(Thread.getAllStackTraces().keySet()).noneMatch(t -> t.getName().startsWith("serial-"));
    }

    @Test
    void aPortThatGoesAwayIsReopenedAndTheControllerReconnects() throws Exception {
        PtyBridge.requireSocat();
        try (Fleet fleet = Fleet.start(FleetConfig.of(1).withBasePort(0).withGpsLockDelayS(0));
             NioLoop loop = new NioLoop("serial-test-loop")) {
            PtyBridge pty = PtyBridge.toTcp(dir, "ttyV0", fleet.port(0));
            SerialLink link = new SerialLink(loop, pty.path().toString(), 57_600);
            link.openPort();
            try (Controller c = new Controller(link, ControllerConfig.defaults(0)).start()) {
                assertThat(c.awaitReady(Duration.ofSeconds(20))).isTrue();
                pty.close();   // the "flight controller" is unplugged: its device disappears
                awaitState(c, ControllerState.LINK_LOST, "link lost after the PTY went away");
                assertThat(link.isConnected()).isFalse();
                try (PtyBridge again = PtyBridge.toTcp(dir, "ttyV0", fleet.port(0))) {
                    long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(20);
                    while (!up(c) && System.nanoTime() < deadline) {
                        TimeUnit.MILLISECONDS.sleep(20);
                    }
                    assertThat(up(c)).as("reconnected: %s", c.state()).isTrue();
                    assertThat(link.isConnected()).isTrue();
                    ParamResult speed = c.getParam("WPNAV_SPEED");
                    assertThat(speed.ok()).as("answers after the reconnection: %s", speed).isTrue();
                }
            }
        }
        assertThat(Thread.getAllStackTraces().keySet()).noneMatch(t -> t.getName().startsWith("serial-")
                && t.isAlive());
    }

    private static boolean up(Controller c) {
        ControllerState s = c.state();
        return s != ControllerState.CONNECTING && s != ControllerState.LINK_LOST && s != ControllerState.CLOSED;
    }

    private static void awaitState(Controller c, ControllerState s, String what) throws InterruptedException {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(20);
        while (c.state() != s && System.nanoTime() < deadline) {
            TimeUnit.MILLISECONDS.sleep(20);
        }
        assertThat(c.state()).as(what).isEqualTo(s);
    }

    @Test
    void aMissingPortIsOneLineListingThePortsThatExist() {
        try (NioLoop loop = new NioLoop("serial-test-loop")) {
            SerialLink link = new SerialLink(loop, dir.resolve("ttyNOPE").toString(), 57_600);
            assertThatThrownBy(link::openPort)
                    .isInstanceOf(SerialLink.SerialPortException.class)
                    .hasMessageContaining("ttyNOPE does not exist")
                    .hasMessageContaining("ports found:")
                    .satisfies(e -> assertThat(e.getMessage()).doesNotContain("\n"));
            link.close();
        }
    }

    @Test
    void aPortAnotherProgramHoldsIsOneLineSayingBusy() throws Exception {
        PtyBridge.requireSocat();
        try (Fleet fleet = Fleet.start(FleetConfig.of(1).withBasePort(0).withGpsLockDelayS(0));
             PtyBridge pty = PtyBridge.toTcp(dir, "ttyV0", fleet.port(0));
             NioLoop loop = new NioLoop("serial-test-loop")) {
            SerialLink first = new SerialLink(loop, pty.path().toString(), 57_600);
            first.openPort();
            try {
                SerialLink second = new SerialLink(loop, pty.path().toString(), 57_600);
                assertThatThrownBy(second::openPort)
                        .isInstanceOf(SerialLink.SerialPortException.class)
                        .hasMessageContaining("cannot be opened (busy")
                        .hasMessageContaining("ports found:")
                        .satisfies(e -> assertThat(e.getMessage()).doesNotContain("\n"));
                second.close();
            } finally {
                first.close();
            }
        }
    }

    @Test
    void symbolicLinksAreResolvedToTheirDevice() throws Exception {
        Path target = java.nio.file.Files.createFile(dir.resolve("dev"));
        Path sym = java.nio.file.Files.createSymbolicLink(dir.resolve("serial0"), target);
        assertThat(SerialLink.resolve(sym.toString())).isEqualTo(target.toRealPath().toString());
        assertThat(SerialLink.resolve("/dev/ttyAMA0")).isEqualTo("/dev/ttyAMA0");
    }
}
