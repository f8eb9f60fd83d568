package org.ardusim.copter;

import static org.assertj.core.api.Assertions.assertThat;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import org.ardusim.copter.CommandResult.Status;
import org.ardusim.link.InMemoryLink;
import org.ardusim.link.ManualLoop;
import org.ardusim.mavlink.CopterMode;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mavlink.MavMissionResult;
import org.ardusim.mavlink.MavResult;
import org.ardusim.mavlink.messages.CommandAck;
import org.ardusim.mavlink.messages.CommandLong;
import org.ardusim.mavlink.messages.Heartbeat;
import org.ardusim.mavlink.messages.MissionCount;
import org.ardusim.mavlink.messages.MissionItemInt;
import org.ardusim.mavlink.messages.MissionItemReached;
import org.ardusim.mavlink.messages.MissionRequest;
import org.ardusim.mavlink.messages.MissionRequestInt;
import org.ardusim.mavlink.messages.RcChannelsOverride;
import org.ardusim.mavlink.messages.SetPositionTargetGlobalInt;
import org.ardusim.mavlink.messages.SetPositionTargetLocalNed;
import org.ardusim.mission.MissionItem;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

@org.junit.jupiter.api.Timeout(10)
/** The Controller's state machine against a scripted peer on an in-memory link, with a fake clock. */
class ControllerTest {
    static final double LAT = 39.482;
    static final double LON = -0.346;

    ManualLoop loop;
    InMemoryLink.Pair pair;
    FakeVehicle v;
    Controller c;
    final List<ControllerState> states = new ArrayList<>();
    final List<String> events = new ArrayList<>();
    long sinceHeartbeatMs;

    @BeforeEach
    void setUp() {
        loop = new ManualLoop();
        pair = InMemoryLink.pair(loop);
        v = new FakeVehicle(pair.b());
        c = new Controller(pair.a(), ControllerConfig.defaults(3));
        c.addListener(new CopterListener() {
            @Override
            public void onStateChanged(int uavId, ControllerState from, ControllerState to) {
                states.add(to);
            }

            @Override
            public void onLinkLost(int uavId, String reason) {
                events.add("lost: " + reason);
            }

            @Override
            public void onLinkUp(int uavId) {
                events.add("up");
            }

            @Override
            public void onModeChanged(int uavId, CopterMode previous, CopterMode current) {
                events.add("mode " + previous + "->" + current);
            }

            @Override
            public void onWaypointReached(int uavId, int seq) {
                events.add("reached " + seq);
            }
        });
        c.start();
        loop.runPending();
    }

    @AfterEach
    void tearDown() {
        c.close();
        loop.runPending();
    }

    /** The value of a future that must already be complete: a test never blocks on the fake loop. */
    static <T> T done(CompletableFuture<T> f) {
        assertThat(f).as("completed").isDone();
        return f.join();
    }

    /** First heartbeat and position; the stream requests are answered; history cleared. */
    void connect() {
        v.mode = CopterMode.GUIDED;
        v.heartbeat();
        v.position(LAT, LON, 0);
        loop.runPending();
        assertThat(c.state()).isEqualTo(ControllerState.IDLE);
        states.clear();
        events.clear();
        v.received.clear();
    }

    /** Moves the fake clock, the vehicle keeping its 1 Hz heartbeat. */
    void advance(long ms) {
        for (long t = 0; t < ms; t += 100) {
            loop.advanceMillis(100);
            sinceHeartbeatMs += 100;
            if (sinceHeartbeatMs >= 1000) {
                sinceHeartbeatMs = 0;
                v.heartbeat();
                loop.runPending();
            }
        }
    }

    @Test
    void firstHeartbeatMakesItIdleAndAsksForStreams() {
        assertThat(c.state()).isEqualTo(ControllerState.CONNECTING);
        v.heartbeat();
        v.position(LAT, LON, 0);
        loop.runPending();
        assertThat(c.state()).isEqualTo(ControllerState.IDLE);
        assertThat(c.readyAsync()).isCompleted();
        assertThat(v.commands(MavCmd.SET_MESSAGE_INTERVAL)).extracting(CommandLong::param1)
                .containsExactly(33f, 1f, 147f, 245f, 42f, 24f, 193f);
        assertThat(v.commands(MavCmd.SET_MESSAGE_INTERVAL).get(0).param2()).isEqualTo(200_000f);
        assertThat(v.commands(MavCmd.REQUEST_MESSAGE)).hasSize(1);
        assertThat(states).containsSubsequence(ControllerState.IDLE, ControllerState.COMMAND_WAIT_ACK,
                ControllerState.IDLE);
        assertThat(events).contains("up", "mode null->STABILIZE");
        assertThat(c.telemetry().latitudeDeg()).isEqualTo(LAT);
        assertThat(c.telemetry().localEastM()).isEqualTo(0.0);
        assertThat(c.telemetry().utmZone()).isEqualTo(30);
    }

    @Test
    void gcsHeartbeatIsSentEverySecond() {
        loop.advanceMillis(3000);
        assertThat(v.got(Heartbeat.class)).hasSizeGreaterThanOrEqualTo(3)
                .allSatisfy(h -> assertThat(h.type()).isEqualTo(6));
    }

    @Test
    void streamsFallBackToRequestDataStreamWhenIntervalUnsupported() {
        v.commandResults.put(MavCmd.SET_MESSAGE_INTERVAL, MavResult.UNSUPPORTED);
        connect();
        assertThat(v.received).isEmpty();
        // the fallback went out during connect(); check by reconnecting
        c.close();
        loop.runPending();
        setUp();
        v.commandResults.put(MavCmd.SET_MESSAGE_INTERVAL, MavResult.UNSUPPORTED);
        v.heartbeat();
        loop.runPending();
        assertThat(v.got(org.ardusim.mavlink.messages.RequestDataStream.class)).hasSize(4);
    }

    @Test
    void commandBeforeTheFirstHeartbeatFailsAtOnceWithLinkLost() {
        CompletableFuture<CommandResult> f = c.armAsync();
        loop.runPending();
        assertThat(f).isCompleted();
        assertThat(done(f).status()).isEqualTo(Status.LINK_LOST);
        assertThat(done(f).message()).contains("no heartbeat yet");
    }

    @Test
    void armRefusedCarriesTheVehicleStatusText() {
        connect();
        v.commandResults.put(MavCmd.COMPONENT_ARM_DISARM, MavResult.DENIED);
        v.commandTexts.put(MavCmd.COMPONENT_ARM_DISARM, "PreArm: GPS not ready");
        CompletableFuture<CommandResult> f = c.armAsync();
        loop.runPending();
        assertThat(done(f).status()).isEqualTo(Status.DENIED);
        assertThat(done(f)).hasToString("DENIED: PreArm: GPS not ready");
        assertThat(done(f).ok()).isFalse();
        assertThat(states).containsExactly(ControllerState.COMMAND_WAIT_ACK, ControllerState.IDLE);
    }

    @Test
    void refusalWithoutTextNamesTheCommandAndMode() {
        connect();
        v.commandResults.put(MavCmd.NAV_TAKEOFF, MavResult.FAILED);
        CompletableFuture<CommandResult> f = c.takeOffAsync(10);
        loop.runPending();
        assertThat(f).as("waiting for a reason to follow the ACK").isNotDone();
        advance(300);
        assertThat(done(f).status()).isEqualTo(Status.FAILED);
        assertThat(done(f).message()).contains("NAV_TAKEOFF", "FAILED", "UAV 3", "GUIDED");
        assertThat(states).containsExactly(ControllerState.COMMAND_WAIT_ACK, ControllerState.IDLE);
    }

    @Test
    void aReasonArrivingJustAfterTheRefusalIsKept() {
        connect();
        v.textsAfterAck = true;
        v.commandResults.put(MavCmd.COMPONENT_ARM_DISARM, MavResult.FAILED);
        v.commandTexts.put(MavCmd.COMPONENT_ARM_DISARM, "PreArm: Need Position Estimate");
        CompletableFuture<CommandResult> f = c.armAsync();
        loop.runPending();
        assertThat(done(f)).hasToString("FAILED: PreArm: Need Position Estimate");
    }

    @Test
    void unansweredCommandIsResentWithIncrementedConfirmationThenTimesOut() {
        connect();
        CompletableFuture<CommandResult> f = c.setSpeedAsync(5);
        loop.runPending();
        advance(3900);
        assertThat(f).isNotDone();
        advance(200);
        assertThat(done(f).status()).isEqualTo(Status.TIMEOUT);
        assertThat(done(f).message()).contains("no COMMAND_ACK", "4 attempts");
        assertThat(v.commands(MavCmd.DO_CHANGE_SPEED)).extracting(CommandLong::confirmation)
                .containsExactly(0, 1, 2, 3);
        assertThat(c.state()).isEqualTo(ControllerState.IDLE);
    }

    @Test
    void lateAckAfterARetryStillCompletes() {
        connect();
        CompletableFuture<CommandResult> f = c.setSpeedAsync(5);
        loop.runPending();
        advance(1500);
        v.send(new CommandAck(MavCmd.DO_CHANGE_SPEED, MavResult.ACCEPTED, 0, 0, 255, 190));
        loop.runPending();
        assertThat(done(f).ok()).isTrue();
    }

    @Test
    void inProgressAckKeepsWaitingWithoutResending() {
        connect();
        CompletableFuture<CommandResult> f = c.commandAsync(MavCmd.PREFLIGHT_REBOOT_SHUTDOWN, 0);
        loop.runPending();
        v.send(new CommandAck(MavCmd.PREFLIGHT_REBOOT_SHUTDOWN, MavResult.IN_PROGRESS, 50, 0, 255, 190));
        loop.runPending();
        advance(2500);
        assertThat(f).isNotDone();
        assertThat(v.commands(MavCmd.PREFLIGHT_REBOOT_SHUTDOWN)).hasSize(1);
        v.send(new CommandAck(MavCmd.PREFLIGHT_REBOOT_SHUTDOWN, MavResult.ACCEPTED, 100, 0, 255, 190));
        loop.runPending();
        assertThat(done(f).ok()).isTrue();
    }

    @Test
    void ackForAnotherCommandIsIgnored() {
        connect();
        CompletableFuture<CommandResult> f = c.setSpeedAsync(5);
        loop.runPending();
        v.send(new CommandAck(MavCmd.NAV_TAKEOFF, MavResult.ACCEPTED, 0, 0, 255, 190));
        loop.runPending();
        assertThat(f).isNotDone();
    }

    @Test
    void commandsQueueInOrderWithOneInFlight() {
        connect();
        CompletableFuture<CommandResult> a = c.setSpeedAsync(3);
        CompletableFuture<CommandResult> b = c.commandAsync(MavCmd.CONDITION_YAW, 90);
        CompletableFuture<CommandResult> d = c.setHomeHereAsync();
        loop.runPending();
        assertThat(v.got(CommandLong.class)).extracting(CommandLong::command).containsExactly(MavCmd.DO_CHANGE_SPEED);
        v.send(new CommandAck(MavCmd.DO_CHANGE_SPEED, MavResult.ACCEPTED, 0, 0, 255, 190));
        loop.runPending();
        assertThat(done(a).ok()).isTrue();
        assertThat(v.got(CommandLong.class)).extracting(CommandLong::command)
                .containsExactly(MavCmd.DO_CHANGE_SPEED, MavCmd.CONDITION_YAW);
        v.send(new CommandAck(MavCmd.CONDITION_YAW, MavResult.UNSUPPORTED, 0, 0, 255, 190));
        loop.runPending();
        assertThat(done(b).status()).isEqualTo(Status.UNSUPPORTED);
        assertThat(v.got(CommandLong.class)).extracting(CommandLong::command).endsWith(MavCmd.DO_SET_HOME);
        assertThat(d).isNotDone();
        assertThat(states).containsExactly(ControllerState.COMMAND_WAIT_ACK, ControllerState.IDLE,
                ControllerState.COMMAND_WAIT_ACK, ControllerState.IDLE, ControllerState.COMMAND_WAIT_ACK);
    }

    @Test
    void anAckAddressedToAnotherGcsIsIgnored() {
        connect();
        CompletableFuture<CommandResult> f = c.setSpeedAsync(5);
        loop.runPending();
        v.send(new CommandAck(MavCmd.DO_CHANGE_SPEED, MavResult.DENIED, 0, 0, 42, 190));
        loop.runPending();
        assertThat(f).isNotDone();
        v.send(new CommandAck(MavCmd.DO_CHANGE_SPEED, MavResult.ACCEPTED, 0, 0, 255, 190));
        loop.runPending();
        assertThat(done(f).ok()).isTrue();
    }

    @Test
    void temporarilyRejectedIsBusy() {
        connect();
        v.commandResults.put(MavCmd.COMPONENT_ARM_DISARM, MavResult.TEMPORARILY_REJECTED);
        CompletableFuture<CommandResult> f = c.armAsync();
        loop.runPending();
        advance(300);
        assertThat(done(f).status()).isEqualTo(Status.BUSY);
    }

    @Test
    void setModeUpdatesTheSnapshotOnAcceptSoAQueuedMoveToPasses() {
        connect();
        v.mode = CopterMode.LOITER;
        v.heartbeat();
        loop.runPending();
        v.commandResults.put(MavCmd.DO_SET_MODE, MavResult.ACCEPTED);
        CompletableFuture<CommandResult> m = c.setModeAsync(CopterMode.GUIDED);
        CompletableFuture<CommandResult> g = c.moveToAsync(LAT + 0.001, LON, 10, false);
        loop.runPending();
        assertThat(done(m).ok()).isTrue();
        assertThat(done(g).ok()).isTrue();
        assertThat(c.telemetry().mode()).isEqualTo(CopterMode.GUIDED);
        SetPositionTargetGlobalInt t = v.got(SetPositionTargetGlobalInt.class).get(0);
        assertThat(t.latInt()).isEqualTo(394830000);
        assertThat(t.alt()).isEqualTo(10f);
        assertThat(t.coordinateFrame()).isEqualTo(6);
        assertThat(events).contains("mode LOITER->GUIDED");
        assertThat(states).contains(ControllerState.SENDING_NO_ACK);
    }

    @Test
    void moveToOutsideGuidedIsDeniedWithoutSendingAnything() {
        connect();
        v.mode = CopterMode.LOITER;
        v.heartbeat();
        loop.runPending();
        CompletableFuture<CommandResult> g = c.moveToAsync(LAT, LON, 10, true);
        CompletableFuture<CommandResult> vel = c.moveVelocityAsync(1, 0, 0);
        loop.runPending();
        assertThat(done(g).status()).isEqualTo(Status.DENIED);
        assertThat(done(g).message()).isEqualTo("moveTo needs GUIDED mode, UAV 3 is in LOITER");
        assertThat(done(vel).status()).isEqualTo(Status.DENIED);
        assertThat(v.got(SetPositionTargetGlobalInt.class)).isEmpty();
        assertThat(v.got(SetPositionTargetLocalNed.class)).isEmpty();
    }

    @Test
    void moveToBlocksUntilTheTargetIsReached() {
        connect();
        CompletableFuture<CommandResult> g = c.moveToAsync(LAT + 0.001, LON, 10, true);
        loop.runPending();
        v.position(LAT + 0.0005, LON, 10);
        loop.runPending();
        assertThat(g).isNotDone();
        v.position(LAT + 0.001, LON + 0.000001, 10.3);
        loop.runPending();
        assertThat(done(g).ok()).isTrue();
    }

    @Test
    void moveVelocitySendsANedVelocityTarget() {
        connect();
        CompletableFuture<CommandResult> f = c.moveVelocityAsync(1, -2, 0.5);
        loop.runPending();
        assertThat(done(f).ok()).isTrue();
        SetPositionTargetLocalNed t = v.got(SetPositionTargetLocalNed.class).get(0);
        assertThat(new float[] {t.vx(), t.vy(), t.vz()}).containsExactly(1f, -2f, 0.5f);
        assertThat(t.typeMask() & 0b111).isEqualTo(0b111);
    }

    @Test
    void takeOffCompletesWhenTheAltitudeIsReachedWithinTolerance() {
        connect();
        v.armed = true;
        v.heartbeat();
        v.commandResults.put(MavCmd.NAV_TAKEOFF, MavResult.ACCEPTED);
        CompletableFuture<CommandResult> f = c.takeOffAsync(10);
        loop.runPending();
        assertThat(v.commands(MavCmd.NAV_TAKEOFF).get(0).param7()).isEqualTo(10f);
        v.position(LAT, LON, 8.5);
        loop.runPending();
        assertThat(f).isNotDone();
        v.position(LAT, LON, 9.1);
        loop.runPending();
        assertThat(done(f).ok()).isTrue();
    }

    @Test
    void takeOffFailsWhenTheVehicleLeavesGuided() {
        connect();
        v.armed = true;
        v.heartbeat();
        v.commandResults.put(MavCmd.NAV_TAKEOFF, MavResult.ACCEPTED);
        CompletableFuture<CommandResult> f = c.takeOffAsync(10);
        loop.runPending();
        v.mode = CopterMode.LAND;
        v.heartbeat();
        loop.runPending();
        assertThat(done(f).status()).isEqualTo(Status.FAILED);
        assertThat(done(f).message()).contains("mode changed to LAND");
    }

    @Test
    void takeOffToleranceFollowsTheIssue() {
        assertThat(Controller.takeOffToleranceM(10)).isEqualTo(1.0);
        assertThat(Controller.takeOffToleranceM(20)).isEqualTo(1.0);
        assertThat(Controller.takeOffToleranceM(40)).isEqualTo(2.0);
        assertThat(Controller.takeOffToleranceM(100)).isEqualTo(2.5);
    }

    @Test
    void invalidArgumentsAreRejectedWithoutSending() {
        connect();
        assertThat(done(c.takeOffAsync(-1)).status()).isEqualTo(Status.INVALID);
        assertThat(done(c.setSpeedAsync(0)).status()).isEqualTo(Status.INVALID);
        assertThat(done(c.overrideRcAsync(5000)).status()).isEqualTo(Status.INVALID);
        assertThat(done(c.getParamAsync("A_NAME_LONGER_THAN_16")).result().status()).isEqualTo(Status.INVALID);
        loop.runPending();
        assertThat(v.received).isEmpty();
    }

    @Test
    void paramGetAndSet() {
        connect();
        v.params.put("WPNAV_SPEED", 500f);
        CompletableFuture<ParamResult> g = c.getParamAsync("WPNAV_SPEED");
        CompletableFuture<CommandResult> s = c.setParamAsync("WPNAV_SPEED", 750);
        CompletableFuture<ParamResult> g2 = c.getParamAsync("WPNAV_SPEED");
        loop.runPending();
        assertThat(done(g).value()).isEqualTo(500.0);
        assertThat(done(s).ok()).isTrue();
        assertThat(done(g2).value()).isEqualTo(750.0);
        assertThat(states).containsExactly(ControllerState.PARAM_GET_WAIT_VALUE, ControllerState.IDLE,
                ControllerState.PARAM_SET_WAIT_VALUE, ControllerState.IDLE, ControllerState.PARAM_GET_WAIT_VALUE,
                ControllerState.IDLE);
    }

    @Test
    void paramTheVehicleDoesNotKeepFails() {
        connect();
        v.params.put("MAV_SYSID", 1f);
        v.readOnlyParams.add("MAV_SYSID");
        CompletableFuture<CommandResult> s = c.setParamAsync("MAV_SYSID", 7);
        loop.runPending();
        assertThat(done(s).status()).isEqualTo(Status.FAILED);
        assertThat(done(s).message()).contains("kept MAV_SYSID=1.0");
    }

    @Test
    void unknownParamTimesOutAfterRetries() {
        connect();
        CompletableFuture<ParamResult> g = c.getParamAsync("NO_SUCH_PARAM");
        loop.runPending();
        advance(4100);
        assertThat(done(g).result().status()).isEqualTo(Status.TIMEOUT);
        assertThat(done(g).result().message()).contains("PARAM_VALUE", "NO_SUCH_PARAM");
    }

    static List<MissionItem> square() {
        return List.of(MissionItem.home(LAT, LON, 10), MissionItem.takeoff(10),
                MissionItem.waypoint(LAT + 0.0005, LON, 10), MissionItem.waypoint(LAT + 0.0005, LON + 0.0005, 10),
                MissionItem.returnToLaunch());
    }

    @Test
    void missionUploadAnswersEachRequestUntilAccepted() {
        connect();
        CompletableFuture<CommandResult> f = c.sendMissionAsync(square());
        loop.runPending();
        assertThat(done(f).ok()).isTrue();
        assertThat(v.got(MissionCount.class).get(0).count()).isEqualTo(5);
        assertThat(v.stored).extracting(MissionItemInt::seq).containsExactly(0, 1, 2, 3, 4);
        assertThat(v.stored.get(2).x()).isEqualTo(394825000);
        assertThat(v.stored.get(2).frame()).isEqualTo(6);
        assertThat(states).containsExactly(ControllerState.MISSION_UPLOAD_WAIT_REQUEST,
                ControllerState.MISSION_UPLOAD_SENDING_ITEMS, ControllerState.IDLE);
    }

    @Test
    void missionUploadAnswersLegacyRequestsWithIntegerItems() {
        connect();
        v.missions = false;
        CompletableFuture<CommandResult> f = c.sendMissionAsync(square().subList(0, 2));
        loop.runPending();
        v.send(new MissionRequest(255, 190, 0, 0));
        loop.runPending();
        assertThat(v.got(MissionItemInt.class)).hasSize(1);
        v.send(new MissionRequest(255, 190, 1, 0));
        v.send(new org.ardusim.mavlink.messages.MissionAck(255, 190, MavMissionResult.ACCEPTED, 0));
        loop.runPending();
        assertThat(done(f).ok()).isTrue();
        assertThat(v.got(org.ardusim.mavlink.messages.MissionItem.class)).isEmpty();
    }

    @Test
    void aMissionReadBackFromArduCopterStorageVerifies() {
        connect();
        v.legacyRequests = true;
        v.arduCopterStorage = true;
        List<MissionItem> sent = List.of(MissionItem.home(LAT, LON, 10), MissionItem.takeoff(10),
                MissionItem.waypoint(39.4833511, LON, 10).withParams(0, 2, 0, 0), MissionItem.changeSpeed(4),
                MissionItem.returnToLaunch());
        CompletableFuture<CommandResult> up = c.sendMissionAsync(sent);
        CompletableFuture<MissionResult> down = c.getMissionAsync();
        loop.runPending();
        assertThat(done(up).ok()).isTrue();
        assertThat(v.stored.get(2).param2()).as("ArduCopter dropped the acceptance radius").isZero();
        assertThat(v.got(MissionRequestInt.class)).as("downloaded with MISSION_REQUEST_INT").hasSize(5);
        List<MissionItem> held = done(down).items();
        for (int i = 1; i < sent.size(); i++) {
            assertThat(ArduCopterMissionRules.difference(sent.get(i), held.get(i), false)).as("item %d", i).isNull();
        }
        assertThat(held.get(2).param2()).isZero();
        assertThat(held.get(3).frame()).isZero();
    }

    @Test
    void missionWithABadItemFailsWithTheVehicleReason() {
        connect();
        v.rejectItem = 2;
        v.rejectResult = MavMissionResult.INVALID_PARAM1;
        CompletableFuture<CommandResult> f = c.sendMissionAsync(square());
        loop.runPending();
        assertThat(done(f).status()).isEqualTo(Status.FAILED);
        assertThat(done(f).message()).isEqualTo("mission rejected: INVALID_PARAM1 at item 2");
    }

    @Test
    void missionUploadResendsTheLastItemWhenTheNextRequestIsLost() {
        connect();
        v.dropItemRequestsOnce = 3;
        CompletableFuture<CommandResult> f = c.sendMissionAsync(square());
        loop.runPending();
        assertThat(f).isNotDone();
        advance(1600);
        assertThat(done(f).ok()).isTrue();
        assertThat(v.got(MissionItemInt.class)).extracting(MissionItemInt::seq).containsExactly(0, 1, 2, 2, 3, 4);
    }

    @Test
    void missionUploadToASilentVehicleTimesOutAfterFiveRetriesAndCancels() {
        connect();
        v.missions = false;
        CompletableFuture<CommandResult> f = c.sendMissionAsync(square());
        loop.runPending();
        advance(8900);
        assertThat(f).isNotDone();
        advance(200);
        assertThat(done(f).status()).isEqualTo(Status.TIMEOUT);
        assertThat(v.got(MissionCount.class)).hasSize(6);
        assertThat(v.got(org.ardusim.mavlink.messages.MissionAck.class)).extracting(a -> a.type())
                .containsExactly(MavMissionResult.OPERATION_CANCELLED);
    }

    @Test
    void missionDownloadRequestsEveryItemAndAcks() {
        connect();
        c.sendMissionAsync(square());
        CompletableFuture<MissionResult> f = c.getMissionAsync();
        loop.runPending();
        MissionResult r = done(f);
        assertThat(r.ok()).isTrue();
        assertThat(r.items()).hasSize(5);
        for (int i = 0; i < 5; i++) {
            assertThat(ArduCopterMissionRules.difference(square().get(i), r.items().get(i), r.floatPositions()))
                    .as("item %d", i).isNull();
        }
        assertThat(v.got(MissionRequestInt.class)).extracting(MissionRequestInt::seq).containsExactly(0, 1, 2, 3, 4);
        assertThat(v.got(org.ardusim.mavlink.messages.MissionAck.class)).last()
                .extracting(a -> a.type()).isEqualTo(MavMissionResult.ACCEPTED);
        assertThat(states).containsSubsequence(ControllerState.MISSION_DOWNLOAD_WAIT_COUNT,
                ControllerState.MISSION_DOWNLOAD_WAIT_ITEM, ControllerState.IDLE);
    }

    @Test
    void missionDownloadReRequestsALostItem() {
        connect();
        c.sendMissionAsync(square());
        loop.runPending();
        v.dropItemRequestsOnce = 2;
        CompletableFuture<MissionResult> f = c.getMissionAsync();
        loop.runPending();
        assertThat(f).isNotDone();
        advance(1600);
        assertThat(done(f).items()).hasSize(5);
        assertThat(v.got(MissionRequestInt.class)).extracting(MissionRequestInt::seq).containsExactly(0, 1, 2, 2, 3,
                4);
    }

    @Test
    void emptyMissionDownloadsAsEmpty() {
        connect();
        CompletableFuture<MissionResult> f = c.getMissionAsync();
        loop.runPending();
        assertThat(done(f).ok()).isTrue();
        assertThat(done(f).items()).isEmpty();
    }

    @Test
    void clearMissionWaitsForTheAck() {
        connect();
        c.sendMissionAsync(square());
        CompletableFuture<CommandResult> f = c.clearMissionAsync();
        loop.runPending();
        assertThat(done(f).ok()).isTrue();
        assertThat(v.stored).isEmpty();
        assertThat(states).contains(ControllerState.MISSION_CLEAR_WAIT_ACK);
    }

    @Test
    void setCurrentWaypointWaitsForTheMatchingMissionCurrent() {
        connect();
        v.answerSetCurrent = false;
        CompletableFuture<CommandResult> f = c.setCurrentWaypointAsync(2);
        loop.runPending();
        v.send(new org.ardusim.mavlink.messages.MissionCurrent(0, 5, 0, 0));
        loop.runPending();
        assertThat(f).isNotDone();
        v.send(new org.ardusim.mavlink.messages.MissionCurrent(2, 5, 0, 0));
        loop.runPending();
        assertThat(done(f).ok()).isTrue();
        assertThat(c.telemetry().currentWaypoint()).isEqualTo(2);
    }

    @Test
    void throttleOnIsSentWithoutAckAndRefreshedUntilReleased() {
        connect();
        CompletableFuture<CommandResult> f = c.setThrottleAsync(1500);
        loop.runPending();
        assertThat(done(f).ok()).isTrue();
        assertThat(states).containsExactly(ControllerState.SENDING_NO_ACK, ControllerState.IDLE);
        advance(1000);
        List<RcChannelsOverride> sent = v.got(RcChannelsOverride.class);
        assertThat(sent).hasSizeGreaterThanOrEqualTo(3);
        assertThat(sent.get(0).chan3Raw()).isEqualTo(1500);
        assertThat(sent.get(0).chan1Raw()).isEqualTo(65535);
        c.releaseRcAsync();
        loop.runPending();
        int n = v.got(RcChannelsOverride.class).size();
        assertThat(v.got(RcChannelsOverride.class).get(n - 1).chan3Raw()).isZero();
        advance(2000);
        assertThat(v.got(RcChannelsOverride.class)).hasSize(n);
    }

    @Test
    void blockingWaitsCountTheLoopsExperimentTimeNotTheWallClocks() throws Exception {
        org.ardusim.time.ManualClock clock = (org.ardusim.time.ManualClock) loop.clock();
        CompletableFuture<Boolean> ready = new CompletableFuture<>();
        Thread protocol = new Thread(() -> ready.complete(c.awaitReady(Duration.ofSeconds(2))));
        protocol.start();
        assertThat(clock.awaitWaiters(1, Duration.ofSeconds(5))).as("the protocol thread waits on the clock").isTrue();
        loop.advanceMillis(1999);
        assertThat(clock.awaitWaiters(1, Duration.ofSeconds(5))).isTrue();
        assertThat(ready).as("2 s of experiment time have not passed").isNotDone();
        loop.advanceMillis(1);
        assertThat(ready.get(5, java.util.concurrent.TimeUnit.SECONDS)).as("timed out in experiment time").isFalse();
        protocol.join(5000);

        CompletableFuture<Boolean> later = new CompletableFuture<>();
        Thread second = new Thread(() -> later.complete(c.awaitReady(Duration.ofHours(1))));
        second.start();
        assertThat(clock.awaitWaiters(1, Duration.ofSeconds(5))).isTrue();
        connect();   // heartbeat and position: the future completes on the loop and wakes the waiter
        assertThat(later.get(5, java.util.concurrent.TimeUnit.SECONDS)).isTrue();
        second.join(5000);
    }

    @Test
    void missedHeartbeatsMarkTheLinkLostAndFailEverythingPending() {
        connect();
        CompletableFuture<CommandResult> a = c.setSpeedAsync(5);
        CompletableFuture<CommandResult> b = c.armAsync();
        loop.runPending();
        loop.advanceMillis(3900);
        assertThat(c.state()).isEqualTo(ControllerState.COMMAND_WAIT_ACK);
        loop.advanceMillis(200);
        assertThat(c.state()).isEqualTo(ControllerState.LINK_LOST);
        assertThat(done(a).status()).isEqualTo(Status.LINK_LOST);
        assertThat(done(b).status()).isEqualTo(Status.LINK_LOST);
        assertThat(done(a).message()).contains("no heartbeat for");
        assertThat(events).anyMatch(e -> e.startsWith("lost: "));
        CompletableFuture<CommandResult> late = c.armAsync();
        loop.runPending();
        assertThat(done(late).status()).isEqualTo(Status.LINK_LOST);
        assertThat(c.telemetry().linkUp()).isFalse();
        // the vehicle comes back
        v.heartbeat();
        loop.runPending();
        assertThat(c.state()).isEqualTo(ControllerState.IDLE);
        assertThat(events).contains("up");
        v.commandResults.put(MavCmd.COMPONENT_ARM_DISARM, MavResult.ACCEPTED);
        CompletableFuture<CommandResult> again = c.armAsync();
        loop.runPending();
        assertThat(done(again).ok()).isTrue();
    }

    @Test
    void aCutLinkFailsTheMissionInFlightAtOnce() {
        connect();
        v.missions = false;
        CompletableFuture<CommandResult> f = c.sendMissionAsync(square());
        loop.runPending();
        pair.a().cut();
        loop.runPending();
        assertThat(done(f).status()).isEqualTo(Status.LINK_LOST);
        assertThat(done(f).message()).contains("cable cut");
        assertThat(c.state()).isEqualTo(ControllerState.LINK_LOST);
        pair.a().restore();
        loop.runPending();
        v.heartbeat();
        loop.runPending();
        assertThat(c.state()).isEqualTo(ControllerState.IDLE);
    }

    @Test
    void waypointReachedIsReportedToListenersAndTheSnapshot() {
        connect();
        v.send(new MissionItemReached(3));
        loop.runPending();
        assertThat(events).contains("reached 3");
        assertThat(c.telemetry().lastReachedWaypoint()).isEqualTo(3);
    }

    @Test
    void framesFromAnotherSystemAreIgnored() {
        connect();
        byte[] hb = org.ardusim.mavlink.MavlinkEncoder.toBytes(new Heartbeat(2, 3, 128, 9, 4, 3), 0, 42, 1);
        pair.b().send(hb, 0, hb.length);
        loop.runPending();
        assertThat(c.telemetry().mode()).isEqualTo(CopterMode.GUIDED);
        assertThat(c.telemetry().armed()).isFalse();
    }

    @Test
    void closeCancelsPendingRequestsAndLaterOnes() {
        connect();
        CompletableFuture<CommandResult> a = c.setSpeedAsync(5);
        loop.runPending();
        c.close();
        loop.runPending();
        assertThat(done(a).status()).isEqualTo(Status.CANCELLED);
        CompletableFuture<CommandResult> late = c.armAsync();
        loop.runPending();
        assertThat(done(late).status()).isEqualTo(Status.CANCELLED);
        assertThat(c.state()).isEqualTo(ControllerState.CLOSED);
        assertThat(loop.pendingTimers()).isZero();
    }

    static final int EKF_GOOD = Readiness.EKF_ATTITUDE | Readiness.EKF_VELOCITY_HORIZ | Readiness.EKF_POS_HORIZ_ABS;
    static final int EKF_CONST_POS = Readiness.EKF_ATTITUDE | Readiness.EKF_VELOCITY_HORIZ
            | Readiness.EKF_CONST_POS_MODE;

    @Test
    void readyToArmWaitsForEverySourceToSayReady() {
        connect();
        CompletableFuture<CommandResult> f = c.readyToArmAsync(Duration.ofSeconds(60));
        loop.runPending();
        v.readiness(true, EKF_CONST_POS, 3);
        loop.runPending();
        assertThat(f).isNotDone();
        v.readiness(false, EKF_GOOD, 3);
        loop.runPending();
        assertThat(f).isNotDone();
        v.readiness(true, EKF_GOOD, 3);
        loop.runPending();
        assertThat(done(f).ok()).isTrue();
        assertThat(c.telemetry().readyToArm()).isTrue();
        assertThat(v.commands(MavCmd.RUN_PREARM_CHECKS)).isEmpty();
    }

    @Test
    void readyToArmTimesOutNamingWhyWithTheVehiclesFreshPreArmReport() {
        connect();
        v.textsAfterAck = true;
        v.commandResults.put(MavCmd.RUN_PREARM_CHECKS, MavResult.ACCEPTED);
        v.commandTexts.put(MavCmd.RUN_PREARM_CHECKS, "PreArm: Need Position Estimate");
        v.readiness(false, EKF_CONST_POS, 3);
        CompletableFuture<CommandResult> f = c.readyToArmAsync(Duration.ofSeconds(30));
        loop.runPending();
        advance(29_900);
        assertThat(f).isNotDone();
        advance(200);
        assertThat(done(f).status()).isEqualTo(Status.TIMEOUT);
        assertThat(done(f).message()).isEqualTo("UAV 3 not ready to arm after 30 s: EKF not using GPS (flags 0x83), "
                + "pre-arm checks failing: PreArm: Need Position Estimate");
        assertThat(v.commands(MavCmd.RUN_PREARM_CHECKS)).hasSize(1);
    }

    @Test
    void readyToArmCanTimeOutWithoutAskingTheVehicle() {
        connect();
        v.readiness(true, EKF_GOOD, 1);
        CompletableFuture<CommandResult> f = c.readyToArmAsync(Duration.ofSeconds(5), false);
        loop.runPending();
        advance(5100);
        assertThat(done(f).message()).endsWith("not ready to arm after 5.0 s: GPS fix 1");
        assertThat(v.commands(MavCmd.RUN_PREARM_CHECKS)).isEmpty();
    }

    @Test
    void readyToArmFailsAtOnceWhenTheLinkGoes() {
        connect();
        CompletableFuture<CommandResult> f = c.readyToArmAsync(Duration.ofSeconds(60));
        loop.runPending();
        pair.a().cut();
        loop.runPending();
        assertThat(done(f).status()).isEqualTo(Status.LINK_LOST);
    }

    @Test
    void runPreArmChecksSaysWhenNoFailureIsReported() {
        connect();
        v.commandResults.put(MavCmd.RUN_PREARM_CHECKS, MavResult.ACCEPTED);
        CompletableFuture<CommandResult> f = c.runPreArmChecksAsync();
        loop.runPending();
        assertThat(f).isNotDone();
        advance(1100);
        assertThat(done(f)).hasToString("SUCCESS: no PreArm failure reported");
    }

    @Test
    void runPreArmChecksOnAVehicleWithoutTheCommandIsUnsupported() {
        connect();
        v.commandResults.put(MavCmd.RUN_PREARM_CHECKS, MavResult.UNSUPPORTED);
        CompletableFuture<CommandResult> f = c.runPreArmChecksAsync();
        loop.runPending();
        assertThat(done(f).status()).isEqualTo(Status.UNSUPPORTED);
    }

    @Test
    void setCurrentWaypointUsesTheAcknowledgedCommandWhenTheVehicleKnowsIt() {
        connect();
        v.commandResults.put(MavCmd.DO_SET_MISSION_CURRENT, MavResult.ACCEPTED);
        CompletableFuture<CommandResult> f = c.setCurrentWaypointAsync(1);
        loop.runPending();
        assertThat(done(f).ok()).isTrue();
        assertThat(v.got(org.ardusim.mavlink.messages.MissionSetCurrent.class)).isEmpty();
        assertThat(states).containsExactly(ControllerState.MISSION_SET_CURRENT_WAIT, ControllerState.IDLE);
    }

    @Test
    void setHomeGoesAsCommandIntWithExactCoordinates() {
        connect();
        v.commandResults.put(MavCmd.DO_SET_HOME, MavResult.ACCEPTED);
        CompletableFuture<CommandResult> f = c.setHomeAsync(39.4833511, -0.3460001, 12.5);
        loop.runPending();
        assertThat(done(f).ok()).isTrue();
        org.ardusim.mavlink.messages.CommandInt ci = v.got(org.ardusim.mavlink.messages.CommandInt.class).get(0);
        assertThat(new int[] {ci.x(), ci.y(), ci.frame()}).containsExactly(394833511, -3460001, 0);
        assertThat(ci.z()).isEqualTo(12.5f);
        assertThat(c.telemetry().homeLatitudeDeg()).isEqualTo(39.4833511);
    }

    @Test
    void zeroPositionsBeforeTheEkfHasOneAreNotAPosition() {
        v.heartbeat();
        v.position(0, 0, 0);
        loop.runPending();
        assertThat(c.state()).isEqualTo(ControllerState.IDLE);
        assertThat(c.readyAsync()).isNotDone();
        assertThat(c.telemetry().hasPosition()).isFalse();
        assertThat(c.telemetry().whyNotReadyToArm()).isEqualTo("no position yet, no SYS_STATUS, EKF or GPS report yet");
        v.position(LAT, LON, 0);
        loop.runPending();
        assertThat(c.readyAsync()).isDone();
        assertThat(c.telemetry().localEastM()).as("origin at the first real position").isZero();
    }

    @Test
    void missionCurrentStateReachesTheSnapshot() {
        connect();
        v.send(new org.ardusim.mavlink.messages.MissionCurrent(4, 4, Telemetry.MISSION_COMPLETE, 1));
        loop.runPending();
        assertThat(c.telemetry().currentWaypoint()).isEqualTo(4);
        assertThat(c.telemetry().missionComplete()).isTrue();
    }

    @Test
    void waitUntilTimesOutOnTheFakeClock() {
        connect();
        CompletableFuture<CommandResult> f = c.waitUntilAsync(t -> t.altitudeRelM() > 100, Duration.ofSeconds(2),
                "high");
        loop.runPending();
        advance(2100);
        assertThat(done(f).status()).isEqualTo(Status.TIMEOUT);
    }
}
