package org.ardusim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.time.Duration;
import java.util.concurrent.atomic.AtomicReference;
import org.ardusim.copter.CommandResult;
import org.ardusim.copter.Controller;
import org.ardusim.copter.ControllerConfig;
import org.ardusim.copter.Copter;
import org.ardusim.link.NioLoop;
import org.ardusim.link.TcpClientLink;
import org.ardusim.mavlink.CopterMode;
import org.ardusim.vehicle.Fleet;
import org.ardusim.vehicle.FleetConfig;
import org.ardusim.time.ExperimentClock;
import org.junit.jupiter.api.Test;

/** The real UAV's protocol-facing copter over a real Controller and embedded vehicle: open, then closed. */
class GatedCopterTest {
    @Test
    void onceClosedItRefusesFlightCommandsButStillReads() throws Exception {
        try (Fleet fleet = Fleet.start(FleetConfig.of(1).withBasePort(0).withGpsLockDelayS(0),
                ExperimentClock.scaled(5));
             NioLoop loop = new NioLoop("test-link-loop");
             Controller c = new Controller(TcpClientLink.localhost(loop, fleet.port(0)), ControllerConfig.defaults(0))
                     .start()) {
            assertThat(c.awaitReady(Duration.ofSeconds(20))).isTrue();
            AtomicReference<String> why = new AtomicReference<>();
            Copter gated = GatedCopter.of(c, why::get);

            assertThat(gated.setMode(CopterMode.GUIDED).ok()).as("open: forwarded").isTrue();
            assertThat(c.telemetry().mode()).isEqualTo(CopterMode.GUIDED);

            why.set("emergency LAND ordered by the companion");
            CommandResult arm = gated.arm();
            assertThat(arm.status()).isEqualTo(CommandResult.Status.DENIED);
            assertThat(arm.message()).contains("emergency LAND");
            assertThat(gated.setMode(CopterMode.LOITER).ok()).isFalse();
            assertThat(gated.takeOff(10).ok()).as("blocking forms go through the gate too").isFalse();
            assertThat(fleet.snapshot(0).armed()).as("nothing reached the vehicle").isFalse();
            assertThat(c.telemetry().mode()).isEqualTo(CopterMode.GUIDED);

            assertThat(gated.telemetry().hasPosition()).as("telemetry still read").isTrue();
            assertThat(gated.getParam("WPNAV_SPEED").result().ok()).as("parameter reads still work").isTrue();
            assertThat(gated.readyToArm(Duration.ofSeconds(10)).ok()).as("waiting for ready-to-arm only reads")
                    .isTrue();
            assertThat(gated.runPreArmChecks().status()).as("asking for the pre-arm checks is no flight command")
                    .isNotEqualTo(CommandResult.Status.DENIED);
            assertThat(gated.uavId()).isZero();
            assertThat(c.land().ok()).as("the runner's own Controller is not gated").isTrue();
        }
    }
}
