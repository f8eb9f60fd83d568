package org.ardusim.copter;

import org.ardusim.mavlink.MavCmd;
import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.ardusim.copter.CommandResult.Status;
import org.ardusim.link.ManualLoop;
import org.ardusim.mavlink.MavFrame;
import org.ardusim.mavlink.MavMissionResult;
import org.ardusim.mavlink.MavResult;
import org.ardusim.mavlink.MavlinkEncoder;
import org.ardusim.mavlink.MavlinkFrame;
import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MavlinkParser;
import org.ardusim.mavlink.messages.CommandAck;
import org.ardusim.mavlink.messages.CommandLong;
import org.ardusim.mavlink.messages.MissionAck;
import org.ardusim.mavlink.messages.MissionClearAll;
import org.ardusim.mavlink.messages.MissionCount;
import org.ardusim.mavlink.messages.MissionCurrent;
import org.ardusim.mavlink.messages.MissionItemInt;
import org.ardusim.mavlink.messages.MissionRequest;
import org.ardusim.mavlink.messages.MissionRequestInt;
import org.ardusim.mavlink.messages.MissionRequestList;
import org.ardusim.mavlink.messages.MissionSetCurrent;
import org.ardusim.mission.MissionItem;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/** The mission sub-protocol alone: a fake clock and a recording host, no link, no Controller. */
class MissionTransferTest {
    static final double LAT = 39.482;
    static final double LON = -0.346;

    ManualLoop loop;
    MissionTransfer mt;
    final List<MavlinkMessage> sent = new ArrayList<>();
    final List<ControllerState> states = new ArrayList<>();
    final List<CommandResult> results = new ArrayList<>();
    String vehicleTexts;

    @BeforeEach
    void setUp() {
        loop = new ManualLoop();
        mt = new MissionTransfer(loop, new MissionTransfer.Host() {
            @Override
            public void send(MavlinkMessage m) {
                sent.add(m);
            }

            @Override
            public void enter(ControllerState s) {
                states.add(s);
            }

            @Override
            public void finished(CommandResult r) {
                results.add(r);
            }

            @Override
            public String vehicleTexts() {
                return vehicleTexts;
            }

            @Override
            public int targetSystem() {
                return 1;
            }

            @Override
            public int targetComponent() {
                return 1;
            }
        }, ControllerConfig.defaults(0));
    }

    /** Delivers {@code m} as the vehicle (system 1) would send it, through the real codec. */
    void vehicle(MavlinkMessage m) {
        byte[] b = MavlinkEncoder.toBytes(m, 0, 1, 1);
        List<MavlinkFrame> frames = new ArrayList<>();
        new MavlinkParser(frames::add).feed(b);
        MavlinkFrame f = frames.get(0);
        if (f.msgId() == CommandAck.ID) {
            mt.processCommandAck(CommandAck.decode(f.reader()));
        } else if (f.msgId() == MissionCurrent.ID) {
            mt.processMissionCurrent(MissionCurrent.decode(f.reader()));
        } else {
            assertThat(mt.onFrame(f)).as("a mission message").isTrue();
        }
    }

    <T> List<T> sent(Class<T> type) {
        return sent.stream().filter(type::isInstance).map(type::cast).toList();
    }

    CommandResult result() {
        assertThat(results).as("work item ended").hasSize(1);
        assertThat(mt.running()).isNull();
        return results.get(0);
    }

    static List<MissionItem> mission() {
        return List.of(MissionItem.home(LAT, LON, 10), MissionItem.takeoff(10),
                MissionItem.waypoint(39.4833511, -0.346, 10).withParams(0, 2, 0, 0), MissionItem.returnToLaunch());
    }

    @Test
    void uploadAnswersArduCopterLegacyRequestsWithIntegerItems() {
        mt.start(mt.upload(mission()));
        assertThat(sent(MissionCount.class)).singleElement().extracting(MissionCount::count).isEqualTo(4);
        for (int seq = 0; seq < 4; seq++) {
            vehicle(new MissionRequest(255, 190, seq, 0));
        }
        vehicle(new MissionAck(255, 190, MavMissionResult.ACCEPTED, 0));
        assertThat(result().ok()).isTrue();
        assertThat(sent(org.ardusim.mavlink.messages.MissionItem.class)).isEmpty();
        List<MissionItemInt> items = sent(MissionItemInt.class);
        assertThat(items).extracting(MissionItemInt::seq).containsExactly(0, 1, 2, 3);
        assertThat(items.get(2).x()).isEqualTo(394833511);
        assertThat(items.get(2).frame()).isEqualTo(MavFrame.GLOBAL_RELATIVE_ALT_INT);
        assertThat(items.get(0).current()).isEqualTo(1);
        assertThat(states).containsExactly(ControllerState.MISSION_UPLOAD_WAIT_REQUEST,
                ControllerState.MISSION_UPLOAD_SENDING_ITEMS, ControllerState.MISSION_UPLOAD_SENDING_ITEMS,
                ControllerState.MISSION_UPLOAD_SENDING_ITEMS, ControllerState.MISSION_UPLOAD_SENDING_ITEMS);
    }

    @Test
    void uploadAnswersIntRequestsWithIntegerItemsToo() {
        mt.start(mt.upload(mission().subList(0, 2)));
        vehicle(new MissionRequestInt(255, 190, 0, 0));
        vehicle(new MissionRequestInt(255, 190, 1, 0));
        vehicle(new MissionAck(255, 190, MavMissionResult.ACCEPTED, 0));
        assertThat(result().ok()).isTrue();
        assertThat(sent(MissionItemInt.class)).hasSize(2);
    }

    @Test
    void uploadKeepsGoingAfterAnInvalidSequenceAckForADuplicate() {
        mt.start(mt.upload(mission()));
        vehicle(new MissionRequest(255, 190, 0, 0));
        vehicle(new MissionRequest(255, 190, 1, 0));
        loop.advanceMillis(1600); // our resend of item 1 crosses the vehicle's request for 2
        vehicle(new MissionRequest(255, 190, 2, 0));
        vehicle(new MissionAck(255, 190, MavMissionResult.INVALID_SEQUENCE, 0));
        assertThat(results).isEmpty();
        vehicle(new MissionRequest(255, 190, 3, 0));
        vehicle(new MissionAck(255, 190, MavMissionResult.ACCEPTED, 0));
        assertThat(result().ok()).isTrue();
        assertThat(sent(MissionItemInt.class)).extracting(MissionItemInt::seq).containsExactly(0, 1, 1, 2, 3);
    }

    @Test
    void uploadRefusedCarriesTheResultTheItemAndTheVehicleText() {
        mt.start(mt.upload(mission()));
        vehicle(new MissionRequest(255, 190, 0, 0));
        vehicleTexts = "Mission item 1 rejected";
        vehicle(new MissionAck(255, 190, MavMissionResult.UNSUPPORTED_FRAME, 0));
        assertThat(result().status()).isEqualTo(Status.UNSUPPORTED);
        assertThat(result().message()).isEqualTo("mission rejected: UNSUPPORTED_FRAME at item 0 (Mission item 1 "
                + "rejected)");
    }

    @Test
    void uploadRejectsARequestOutsideTheMission() {
        mt.start(mt.upload(mission()));
        vehicle(new MissionRequest(255, 190, 7, 0));
        assertThat(result().status()).isEqualTo(Status.FAILED);
        assertThat(result().message()).contains("item 7 of a 4-item mission");
        assertThat(sent(MissionAck.class)).extracting(MissionAck::type)
                .containsExactly(MavMissionResult.OPERATION_CANCELLED);
    }

    @Test
    void uploadAcceptedEarlyIsAFailure() {
        mt.start(mt.upload(mission()));
        vehicle(new MissionRequest(255, 190, 0, 0));
        vehicle(new MissionAck(255, 190, MavMissionResult.ACCEPTED, 0));
        assertThat(result().status()).isEqualTo(Status.FAILED);
        assertThat(result().message()).contains("after item 0 of 4");
    }

    @Test
    void uploadToASilentVehicleResendsTheCountThenTimesOutAndCancels() {
        mt.start(mt.upload(mission()));
        loop.advanceMillis(1500 * 6 - 100);
        assertThat(results).isEmpty();
        loop.advanceMillis(200);
        assertThat(result().status()).isEqualTo(Status.TIMEOUT);
        assertThat(result().message()).isEqualTo("no MISSION_REQUEST for sendMission (4 items) after 6 attempts");
        assertThat(sent(MissionCount.class)).hasSize(6);
        assertThat(sent(MissionAck.class)).extracting(MissionAck::type)
                .containsExactly(MavMissionResult.OPERATION_CANCELLED);
    }

    @Test
    void anotherGcsTransferDoesNotDriveOurs() {
        mt.start(mt.upload(mission()));
        vehicle(new MissionRequest(42, 190, 0, 0));
        vehicle(new MissionRequest(255, 190, 0, 2)); // fence, not mission
        assertThat(sent(MissionItemInt.class)).isEmpty();
    }

    @Test
    void downloadAsksWithRequestIntAndReadsIntegerItemsExactly() {
        MissionTransfer.Download d = mt.download();
        mt.start(d);
        assertThat(sent(MissionRequestList.class)).hasSize(1);
        vehicle(new MissionCount(255, 190, 2, 0));
        vehicle(new MissionItemInt(255, 190, 0, MavFrame.GLOBAL, 16, 0, 1, 0, 0, 0, 0, 394820000, -3460000, 10, 0));
        vehicle(new MissionItemInt(255, 190, 1, MavFrame.GLOBAL_RELATIVE_ALT, 16, 0, 1, 5, 0, 0, 0, 394833511,
                -3460000, 10, 0));
        assertThat(result().ok()).isTrue();
        assertThat(sent(MissionRequestInt.class)).extracting(MissionRequestInt::seq).containsExactly(0, 1);
        assertThat(sent(MissionAck.class)).extracting(MissionAck::type).containsExactly(MavMissionResult.ACCEPTED);
        assertThat(d.items()).hasSize(2);
        assertThat(d.items().get(1).latE7()).isEqualTo(394833511);
        assertThat(d.floatPositions).isFalse();
        assertThat(states).containsExactly(ControllerState.MISSION_DOWNLOAD_WAIT_COUNT,
                ControllerState.MISSION_DOWNLOAD_WAIT_ITEM);
    }

    @Test
    void downloadStillReadsALegacyFloatItemAndSaysSo() {
        MissionTransfer.Download d = mt.download();
        mt.start(d);
        vehicle(new MissionCount(255, 190, 1, 0));
        vehicle(new org.ardusim.mavlink.messages.MissionItem(255, 190, 0, MavFrame.GLOBAL_RELATIVE_ALT, 16, 0, 1, 0,
                0, 0, 0, 39.4833511f, -0.346f, 10, 0));
        assertThat(result().ok()).isTrue();
        assertThat(d.items().get(0).latDeg()).isCloseTo(39.4833511, org.assertj.core.data.Offset.offset(1e-5));
        assertThat(d.floatPositions).isTrue();
    }

    @Test
    void downloadReRequestsALostItemThenGivesUp() {
        mt.start(mt.download());
        vehicle(new MissionCount(255, 190, 3, 0));
        loop.advanceMillis(1600);
        assertThat(sent(MissionRequestInt.class)).extracting(MissionRequestInt::seq).containsExactly(0, 0);
        loop.advanceMillis(1500 * 5);
        assertThat(result().status()).isEqualTo(Status.TIMEOUT);
        assertThat(result().message()).contains("no MISSION_ITEM 0");
    }

    @Test
    void downloadDeniedWhileAnotherGcsUploads() {
        mt.start(mt.download());
        vehicle(new MissionAck(255, 190, MavMissionResult.DENIED, 0));
        assertThat(result().status()).isEqualTo(Status.DENIED);
    }

    @Test
    void emptyDownloadIsAcknowledged() {
        MissionTransfer.Download d = mt.download();
        mt.start(d);
        vehicle(new MissionCount(255, 190, 0, 0));
        assertThat(result().ok()).isTrue();
        assertThat(d.items()).isEmpty();
        assertThat(sent(MissionAck.class)).hasSize(1);
    }

    @Test
    void clearWaitsForTheAck() {
        mt.start(mt.clear());
        assertThat(sent(MissionClearAll.class)).hasSize(1);
        vehicle(new MissionAck(255, 190, MavMissionResult.ACCEPTED, 0));
        assertThat(result().ok()).isTrue();
        assertThat(states).containsExactly(ControllerState.MISSION_CLEAR_WAIT_ACK);
    }

    @Test
    void setCurrentUsesTheAcknowledgedCommand() {
        mt.start(mt.setCurrent(1));
        CommandLong c = sent(CommandLong.class).get(0);
        assertThat(c.command()).isEqualTo(MavCmd.DO_SET_MISSION_CURRENT);
        assertThat(c.param1()).isEqualTo(1f);
        vehicle(new MissionCurrent(0, 3, 2, 0));
        assertThat(results).isEmpty();
        vehicle(new CommandAck(MavCmd.DO_SET_MISSION_CURRENT, MavResult.ACCEPTED, 0, 0, 255, 190));
        assertThat(result().ok()).isTrue();
        assertThat(sent(MissionSetCurrent.class)).isEmpty();
    }

    @Test
    void setCurrentOfAMissingItemIsDenied() {
        mt.start(mt.setCurrent(9));
        vehicle(new CommandAck(MavCmd.DO_SET_MISSION_CURRENT, MavResult.DENIED, 0, 0, 255, 190));
        assertThat(result().status()).isEqualTo(Status.DENIED);
        assertThat(result().message()).contains("no item 9");
    }

    @Test
    void setCurrentFallsBackToTheMessageWhenTheCommandIsUnknown() {
        mt.start(mt.setCurrent(2));
        vehicle(new CommandAck(MavCmd.DO_SET_MISSION_CURRENT, MavResult.UNSUPPORTED, 0, 0, 255, 190));
        assertThat(sent(MissionSetCurrent.class)).extracting(MissionSetCurrent::seq).containsExactly(2);
        vehicle(new MissionCurrent(1, 3, 2, 0));
        assertThat(results).isEmpty();
        vehicle(new MissionCurrent(2, 3, 2, 0));
        assertThat(result().ok()).isTrue();
    }

    @Test
    void setCurrentResendsWithConfirmationThenTimesOut() {
        mt.start(mt.setCurrent(1));
        loop.advanceMillis(4100);
        assertThat(sent(CommandLong.class)).extracting(CommandLong::confirmation).containsExactly(0, 1, 2, 3);
        assertThat(result().status()).isEqualTo(Status.TIMEOUT);
        assertThat(result().message()).isEqualTo("no COMMAND_ACK for setCurrentWaypoint 1 after 4 attempts");
    }

    @Test
    void cancelStopsTheTimerSilently() {
        mt.start(mt.upload(mission()));
        mt.cancel();
        loop.advanceMillis(20_000);
        assertThat(results).isEmpty();
        assertThat(sent(MissionCount.class)).hasSize(1);
        assertThat(loop.pendingTimers()).isZero();
    }
}
