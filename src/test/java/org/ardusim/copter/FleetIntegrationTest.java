package org.ardusim.copter;

import static org.assertj.core.api.Assertions.assertThat;

import java.time.Duration;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import org.ardusim.copter.CommandResult.Status;
import org.ardusim.link.NioLoop;
import org.ardusim.link.TcpClientLink;
import org.ardusim.mavlink.CopterMode;
import org.ardusim.mission.MissionItem;
import org.ardusim.vehicle.Fleet;
import org.ardusim.vehicle.FleetConfig;
import org.ardusim.time.ExperimentClock;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInstance;
import org.junit.jupiter.api.Timeout;

/** Every Copter call against the embedded ArduCopter fleet over real TCP (ephemeral ports, speed-up 10). */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
@Timeout(value = 90, unit = TimeUnit.SECONDS)
class FleetIntegrationTest {
    static final Duration READY = Duration.ofSeconds(20);
    Fleet fleet;
    NioLoop loop;

    @BeforeAll
    void startFleet() throws Exception {
        fleet = Fleet.start(FleetConfig.of(4).withBasePort(0).withGpsLockDelayS(0), ExperimentClock.scaled(10));
        loop = new NioLoop("test-link-loop");
    }

    @AfterAll
    void stop() {
        loop.close();
        fleet.close();
    }

    Controller connect(Fleet f, int i) {
        Controller c = new Controller(TcpClientLink.localhost(loop, f.port(i)), ControllerConfig.defaults(i)).start();
        assertThat(c.awaitReady(READY)).as("UAV %d ready", i).isTrue();
        return c;
    }

    static double north(double lat, double metres) {
        return lat + metres / 111_000.0;
    }

    @Test
    void happyPathFlightUsesEveryCall() {
        try (Controller c = connect(fleet, 0)) {
            Telemetry t0 = c.telemetry();
            assertThat(t0.linkUp()).isTrue();
            assertThat(t0.latitudeDeg()).isCloseTo(39.482, org.assertj.core.data.Offset.offset(1e-4));
            assertThat(t0.utmZone()).isEqualTo(30);
            assertThat(t0.batteryVoltageV()).isPositive();

            ParamResult speed = c.getParam("WPNAV_SPEED");
            assertThat(speed.ok()).as("%s", speed).isTrue();
            assertThat(c.setParam("WPNAV_SPEED", 800).ok()).isTrue();
            assertThat(c.getParam("WPNAV_SPEED").value()).isEqualTo(800.0);

            assertThat(c.setMode(CopterMode.GUIDED).ok()).isTrue();
            CommandResult armed = c.arm();
            assertThat(armed.ok()).as("%s", armed).isTrue();
            CommandResult up = c.takeOff(10);
            assertThat(up.ok()).as("%s", up).isTrue();
            assertThat(c.telemetry().altitudeRelM()).isGreaterThanOrEqualTo(9.0);
            assertThat(c.telemetry().flying()).isTrue();

            assertThat(c.setSpeed(8).ok()).isTrue();
            double targetLat = north(t0.latitudeDeg(), 40);
            CommandResult moved = c.moveTo(targetLat, t0.longitudeDeg(), 12);
            assertThat(moved.ok()).as("%s", moved).isTrue();
            assertThat(c.telemetry().localNorthM()).isCloseTo(40, org.assertj.core.data.Offset.offset(2.0));

            assertThat(c.moveTo(t0.latitudeDeg(), t0.longitudeDeg(), 12, false).ok()).isTrue();
            assertThat(c.moveVelocity(0, 2, 0).ok()).isTrue();
            assertThat(c.waitUntil(t -> t.velocityEastMps() > 1, Duration.ofSeconds(20), "moving east").ok())
                    .isTrue();
            assertThat(c.setHomeHere().ok()).isTrue();
            assertThat(c.setThrottle(1500).ok()).isTrue();
            assertThat(c.releaseRc().ok()).isTrue();

            CommandResult land = c.land();
            assertThat(land.ok()).as("%s", land).isTrue();
            assertThat(c.waitUntil(t -> !t.armed(), Duration.ofSeconds(60), "landed and disarmed").ok()).isTrue();
            assertThat(c.telemetry().mode()).isEqualTo(CopterMode.LAND);
        }
    }

    @Test
    void refusalsCarryTheRightReason() {
        try (Controller c = connect(fleet, 1)) {
            assertThat(c.setMode(CopterMode.STABILIZE).ok()).isTrue();
            CommandResult take = c.takeOff(10);   // ArduCopter: COMMAND_ACK FAILED, no text
            assertThat(take.status()).isEqualTo(Status.FAILED);
            assertThat(take.message()).contains("NAV_TAKEOFF FAILED by UAV 1 (mode STABILIZE)");

            CommandResult move = c.moveTo(39.483, -0.346, 10);
            assertThat(move.status()).isEqualTo(Status.DENIED);
            assertThat(move.message()).contains("needs GUIDED");

            CommandResult badMode = c.setMode(CopterMode.ACRO);
            assertThat(badMode.ok()).isFalse();
            assertThat(badMode.message()).contains("Mode change to ACRO failed");

            CommandResult range = c.setParam("ANGLE_MAX", 1e9);
            assertThat(range.status()).isEqualTo(Status.FAILED);
            assertThat(range.message()).contains("ANGLE_MAX");

            assertThat(c.overrideRc(0, 0, 1900).ok()).isTrue();
            CommandResult throttleHigh = c.arm();
            assertThat(throttleHigh.ok()).isFalse();
            assertThat(throttleHigh.message()).isEqualTo("Arm: Throttle too high");
            assertThat(c.releaseRc().ok()).isTrue();

            SimpleCopter paper = new SimpleCopter(c);
            assertThat(paper.doTakeOff(5)).isFalse();
            assertThat(paper.lastResult().message()).contains("NAV_TAKEOFF FAILED");
            assertThat(paper.getParam("WPNAV_SPEED")).isPositive();
            assertThat(paper.setSpeed(4)).as("ArduCopter refuses DO_CHANGE_SPEED outside AUTO, GUIDED, RTL").isFalse();
            assertThat(paper.getWPList()).isNotNull();

            ParamResult unknown = c.getParam("NO_SUCH_PARAM");
            assertThat(unknown.result().status()).isEqualTo(Status.TIMEOUT);

            List<MissionItem> bad = List.of(MissionItem.home(39.482, -0.346, 10), MissionItem.takeoff(10),
                    MissionItem.waypoint(95.0, -0.346, 10));
            CommandResult sent = c.sendMission(bad);
            assertThat(sent.ok()).isFalse();
            assertThat(sent.message()).contains("INVALID_PARAM5_X");
        }
    }

    @Test
    void groundCallsAndReturnToLaunch() {
        try (Controller c = connect(fleet, 3)) {
            Telemetry t0 = c.telemetry();
            assertThat(c.setMode(CopterMode.GUIDED).ok()).isTrue();
            assertThat(c.arm().ok()).isTrue();
            assertThat(c.telemetry().armed()).isTrue();
            assertThat(c.disarm().ok()).isTrue();
            assertThat(c.telemetry().armed()).isFalse();
            CommandResult home = c.setHome(t0.latitudeDeg() + 0.0001, t0.longitudeDeg(), t0.altitudeAmslM());
            assertThat(home.ok()).as("%s", home).isTrue();
            assertThat(c.telemetry().homeLatitudeDeg()).isCloseTo(t0.latitudeDeg() + 0.0001,
                    org.assertj.core.data.Offset.offset(1e-6));
            assertThat(c.setHomeHere().ok()).isTrue();
            assertThat(c.overrideRc(1500, 1500, 1000, 1500).ok()).isTrue();
            assertThat(c.releaseRc().ok()).isTrue();
            assertThat(c.arm().ok()).isTrue();
            assertThat(c.takeOff(5).ok()).isTrue();
            assertThat(c.returnToLaunch().ok()).isTrue();
            assertThat(c.telemetry().mode()).isEqualTo(CopterMode.RTL);
            assertThat(c.waitUntil(t -> !t.armed(), Duration.ofSeconds(80), "back home and disarmed").ok()).isTrue();
        }
    }

    @Test
    void missionHelperLoadsStartsAndFliesAMission() {
        try (Controller c = connect(fleet, 2)) {
            Telemetry t0 = c.telemetry();
            double lat = t0.latitudeDeg();
            double lon = t0.longitudeDeg();
            MissionHelper m = new MissionHelper(c);
            List<Integer> reached = new CopyOnWriteArrayList<>();
            m.onWaypointReached(reached::add);
            List<MissionItem> items = List.of(MissionItem.takeoff(10), MissionItem.waypoint(north(lat, 25), lon, 10),
                    MissionItem.waypoint(north(lat, 25), lon + 0.0003, 10), MissionItem.land(0, 0));
            CommandResult loaded = m.load(items);
            assertThat(loaded.ok()).as("%s", loaded).isTrue();

            MissionResult got = c.getMission();
            assertThat(got.items()).hasSize(5);
            assertThat(c.setCurrentWaypoint(2).ok()).isTrue();
            assertThat(c.setCurrentWaypoint(1).ok()).isTrue();

            CommandResult started = m.start();
            assertThat(started.ok()).as("%s", started).isTrue();
            assertThat(c.telemetry().mode()).isEqualTo(CopterMode.AUTO);
            assertThat(c.waitUntil(t -> t.altitudeRelM() > 3, Duration.ofSeconds(30), "climbing").ok()).isTrue();
            assertThat(m.pause().ok()).isTrue();
            assertThat(m.resume().ok()).isTrue();
            assertThat(c.waitUntil(t -> t.flying() && !t.armed() || !t.armed(), Duration.ofSeconds(80),
                    "mission flown and landed").ok()).isTrue();
            assertThat(reached).contains(2, 3);
            assertThat(c.clearMission().ok()).isTrue();
            assertThat(c.getMission().items()).hasSizeLessThanOrEqualTo(1);
        }
    }

    @Test
    void readinessWaitsForTheEmbeddedVehicleGpsLockThenArmingWorks() throws Exception {
        try (Fleet late = Fleet.start(FleetConfig.of(1).withBasePort(0).withGpsLockDelayS(20),
                ExperimentClock.scaled(10));
             Controller c = new Controller(TcpClientLink.localhost(loop, late.port(0)),
                     ControllerConfig.defaults(0)).start()) {
            assertThat(c.awaitLinkUp(READY)).isTrue();
            CommandResult early = c.readyToArm(Duration.ofMillis(200));
            assertThat(early.status()).as("%s", early).isEqualTo(Status.TIMEOUT);
            assertThat(c.telemetry().readyToArm()).isFalse();
            CommandResult ready = c.readyToArm(READY);
            assertThat(ready.ok()).as("%s", ready).isTrue();
            assertThat(c.setMode(CopterMode.GUIDED).ok()).isTrue();
            CommandResult arm = c.arm();
            assertThat(arm.ok()).as("armable once ready: %s", arm).isTrue();
            assertThat(c.disarm().ok()).isTrue();
        }
    }

    @Test
    void beforeGpsLockGuidedIsAcceptedAndArmingRefusedWithTheVehicleReason() throws Exception {
        try (Fleet noGps = Fleet.start(FleetConfig.of(1).withBasePort(0).withGpsLockDelayS(1e6));
             Controller c = new Controller(TcpClientLink.localhost(loop, noGps.port(0)),
                     ControllerConfig.defaults(0)).start()) {
            assertThat(c.awaitLinkUp(READY)).isTrue();
            assertThat(c.readyAsync()).isNotDone();
            // like ArduCopter (Copter::set_mode ignores the checks while disarmed), GUIDED is accepted before
            // the EKF has a position; arming is where the vehicle refuses, with its reason
            CommandResult guided = c.setMode(CopterMode.GUIDED);
            assertThat(guided.ok()).as("%s", guided).isTrue();
            CommandResult arm = c.arm();
            assertThat(arm.ok()).isFalse();
            assertThat(arm.message()).contains("Arm: ");
            assertThat(c.telemetry().armed()).isFalse();
        }
    }

    @Test
    void vehicleStoppedMidCommandFailsWithLinkLostThenReconnects() throws Exception {
        Fleet one = Fleet.start(FleetConfig.of(1).withBasePort(0).withGpsLockDelayS(0), ExperimentClock.scaled(5));
        int port = one.port(0);
        try (Controller c = connect(one, 0)) {
            List<String> lost = new CopyOnWriteArrayList<>();
            c.addListener(new CopterListener() {
                @Override
                public void onLinkLost(int uavId, String reason) {
                    lost.add(reason);
                }
            });
            assertThat(c.setMode(CopterMode.GUIDED).ok()).isTrue();
            assertThat(c.arm().ok()).isTrue();
            CompletableFuture<CommandResult> climb = c.takeOffAsync(40);
            assertThat(c.waitUntil(t -> t.altitudeRelM() > 2, Duration.ofSeconds(30), "airborne").ok()).isTrue();
            one.close();
            CommandResult r = climb.get(10, TimeUnit.SECONDS);
            assertThat(r.status()).isEqualTo(Status.LINK_LOST);
            assertThat(c.arm().status()).isEqualTo(Status.LINK_LOST);
            assertThat(lost).hasSize(1);
            assertThat(c.state()).isEqualTo(ControllerState.LINK_LOST);

            try (Fleet again = Fleet.start(FleetConfig.of(1).withBasePort(port).withGpsLockDelayS(0))) {
                assertThat(again.port(0)).isEqualTo(port);
                assertThat(c.awaitReady(READY)).isTrue();
                assertThat(c.state().busy() || c.state() == ControllerState.IDLE).isTrue();
                assertThat(c.getParam("WPNAV_SPEED").ok()).isTrue();
            }
        } finally {
            one.close();
        }
    }
}
