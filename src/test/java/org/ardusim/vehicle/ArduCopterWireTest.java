package org.ardusim.vehicle;

import static org.ardusim.vehicle.FleetHarness.LON;
import static org.ardusim.vehicle.FleetHarness.T;
import static org.ardusim.vehicle.FleetHarness.latE7;
import static org.ardusim.vehicle.FleetHarness.setMode;
import static org.ardusim.vehicle.FleetHarness.streams;
import static org.ardusim.vehicle.FleetHarness.takeoff;
import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.ardusim.mavlink.CopterMode;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mavlink.MavFrame;
import org.ardusim.mavlink.MavLandedState;
import org.ardusim.mavlink.MavMissionResult;
import org.ardusim.mavlink.MavModeFlag;
import org.ardusim.mavlink.MavResult;
import org.ardusim.mavlink.MavState;
import org.ardusim.mavlink.messages.CommandAck;
import org.ardusim.mavlink.messages.EkfStatusReport;
import org.ardusim.mavlink.messages.ExtendedSysState;
import org.ardusim.mavlink.messages.GlobalPositionInt;
import org.ardusim.mavlink.messages.GpsGlobalOrigin;
import org.ardusim.mavlink.messages.GpsRawInt;
import org.ardusim.mavlink.messages.Heartbeat;
import org.ardusim.mavlink.messages.LocalPositionNed;
import org.ardusim.mavlink.messages.MissionAck;
import org.ardusim.mavlink.messages.MissionCount;
import org.ardusim.mavlink.messages.MissionCurrent;
import org.ardusim.mavlink.messages.MissionItemInt;
import org.ardusim.mavlink.messages.MissionItemReached;
import org.ardusim.mavlink.messages.MissionRequest;
import org.ardusim.mavlink.messages.MissionRequestInt;
import org.ardusim.mavlink.messages.MissionRequestList;
import org.ardusim.mavlink.messages.SetMode;
import org.ardusim.mavlink.messages.Statustext;
import org.ardusim.mavlink.messages.SysStatus;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/**
 * The embedded vehicle answers on the wire as ArduCopter SITL 4.7 does, over real TCP: one test per difference the
 * conformance harness found (each fails on the vehicle as it was before).
 */
class ArduCopterWireTest {
    private static final long PREARM = 0x10000000L;
    private FleetHarness h;

    @BeforeEach
    void setUp() {
        h = new FleetHarness();
    }

    @AfterEach
    void tearDown() throws Exception {
        h.close();
    }

    private static MissionItemInt item(int seq, int frame, int cmd, float p1, float p2, double north, float alt) {
        return new MissionItemInt(1, 1, seq, frame, cmd, 0, 1, p1, p2, 0, 0, seq == 0 || north != 0 ? latE7(north) : 0,
                seq == 0 || north != 0 ? (int) Math.round(LON * 1e7) : 0, alt, 0);
    }

    /** Home, take-off to 10 m, a waypoint 20 m north, a DO_CHANGE_SPEED, a last waypoint 30 m north. */
    private static List<MissionItemInt> shortMission() {
        int rel = MavFrame.GLOBAL_RELATIVE_ALT_INT;
        return List.of(item(0, MavFrame.GLOBAL, MavCmd.NAV_WAYPOINT, 0, 0, 0, 10),
                item(1, rel, MavCmd.NAV_TAKEOFF, 0, 0, 0, 10),
                item(2, rel, MavCmd.NAV_WAYPOINT, 0, 2, 20, 10),
                new MissionItemInt(1, 1, 3, MavFrame.MISSION, MavCmd.DO_CHANGE_SPEED, 0, 1, 1, 5, -1, 0, 0, 0, 0, 0),
                item(4, rel, MavCmd.NAV_WAYPOINT, 0, 0, 30, 10));
    }

    /** Uploads, answering MISSION_REQUEST (the only request 4.7 sends); returns the texts seen. */
    private static List<String> upload(TestGcs g, List<MissionItemInt> items) throws IOException {
        g.mark();
        g.send(new MissionCount(1, 1, items.size(), 0));
        for (int i = 0; i < items.size(); i++) {
            final int seq = i;
            g.next(MissionRequest.class, r -> r.seq() == seq, T);
            g.send(items.get(i));
        }
        assertThat(g.next(MissionAck.class, T).type()).isEqualTo(MavMissionResult.ACCEPTED);
        List<String> texts = new ArrayList<>();
        g.all(Statustext.class).forEach(s -> texts.add(s.text()));
        return texts;
    }

    @Test
    void readinessIsSignalledByThePreArmBitTheEkfAndTheGpsAsSitlDoes() throws Exception {
        h.start(1, 20, 20);
        TestGcs g = h.gcs(0);
        streams(g, 10);
        SysStatus early = g.next(SysStatus.class, T);
        assertThat(early.onboardControlSensorsPresent() & PREARM).as("pre-arm bit present").isNotZero();
        assertThat(early.onboardControlSensorsEnabled() & PREARM).as("pre-arm bit enabled").isNotZero();
        assertThat(early.onboardControlSensorsHealth() & PREARM).as("not healthy before ready").isZero();
        assertThat(g.next(EkfStatusReport.class, T).flags() & 0x10).as("no absolute position yet").isZero();
        assertThat(g.next(GpsRawInt.class, T).fixType()).isLessThan(3);
        GlobalPositionInt unlocated = g.next(GlobalPositionInt.class, T);
        assertThat(List.of(unlocated.lat(), unlocated.lon(), unlocated.alt())).as("no EKF origin: at 0, 0, 0")
                .containsExactly(0, 0, 0);
        assertThat(g.all(LocalPositionNed.class)).as("no LOCAL_POSITION_NED without an origin").isEmpty();
        g.mark();
        assertThat(g.commandAck(MavCmd.COMPONENT_ARM_DISARM, 1)).isEqualTo(MavResult.FAILED);
        assertThat(g.awaitText("Arm: ", T).text()).isEqualTo("Arm: AHRS: waiting for home");
        // ArduCopter lets a disarmed vehicle enter any mode; the arming checks guard the flight
        assertThat(g.commandAck(MavCmd.DO_SET_MODE, MavModeFlag.CUSTOM_MODE_ENABLED, CopterMode.GUIDED.number()))
                .isEqualTo(MavResult.ACCEPTED);
        g.awaitText("EKF3 IMU0 is using GPS", Duration.ofSeconds(30));
        g.next(GpsGlobalOrigin.class, T);
        g.next(SysStatus.class, s -> (s.onboardControlSensorsHealth() & PREARM) != 0, T);
        EkfStatusReport ekf = g.next(EkfStatusReport.class, T);
        assertThat(ekf.flags() & 0x13).isEqualTo(0x13);
        assertThat(ekf.flags() & 0x80).as("not in constant-position mode").isZero();
        assertThat(g.next(GpsRawInt.class, T).fixType()).as("SITL's GPS reports RTK fixed").isEqualTo(6);
        g.mark();
        g.command(MavCmd.REQUEST_MESSAGE, GpsGlobalOrigin.ID);
        GpsGlobalOrigin o = g.next(GpsGlobalOrigin.class, T);
        assertThat(o.latitude()).isEqualTo(394820000);
        assertThat(g.next(GlobalPositionInt.class, T).lat()).as("located once the origin is set").isEqualTo(394820000);
        g.next(LocalPositionNed.class, T);
        assertThat(g.commandAck(MavCmd.COMPONENT_ARM_DISARM, 1)).isEqualTo(MavResult.ACCEPTED);
    }

    @Test
    void missionCurrentSaysCompleteAtTheEndAndAfterLanding() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        streams(g, 10);
        List<String> texts = upload(g, shortMission());
        assertThat(texts).contains("Flight plan received");
        g.mark();
        assertThat(g.next(MissionCurrent.class, T).missionState()).as("NOT_STARTED").isEqualTo(2);
        takeoff(g, 10);
        g.mark();
        setMode(g, CopterMode.AUTO);
        g.next(MissionCurrent.class, m -> m.missionState() == 3 && m.missionMode() == 1, T);
        MissionCurrent done = g.next(MissionCurrent.class, m -> m.missionState() == 5, Duration.ofSeconds(60));
        assertThat(done.seq()).isEqualTo(4);
        // ArduCopter: the waypoint and the DO command after it complete together: only the DO one is reported
        assertThat(g.all(MissionItemReached.class).stream().map(MissionItemReached::seq)).containsExactly(1, 3, 4);
        List<String> t = new ArrayList<>();
        g.all(Statustext.class).forEach(s -> t.add(s.text()));
        assertThat(t).containsSubsequence("Mission: 1 Takeoff", "Mission: 2 WP", "Reached command #2",
                "Mission: 3 ChangeSpeed", "Mission: 4 WP", "Reached command #4");
        assertThat(t).doesNotContain("Mission complete");
        setMode(g, CopterMode.LAND);
        g.awaitHeartbeat(x -> (x.baseMode() & MavModeFlag.SAFETY_ARMED) == 0, Duration.ofSeconds(60));
        g.mark();
        MissionCurrent after = g.next(MissionCurrent.class, T);
        assertThat(after.missionState()).as("still COMPLETE after landing").isEqualTo(5);
        assertThat(after.seq()).as("disarming resets the mission's current item").isZero();
    }

    @Test
    void heartbeatCarriesArduCoptersBaseModeAndSystemStatus() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        upload(g, shortMission());
        FleetHarness.takeoff(g, 10);
        g.mark();
        Heartbeat flying = g.awaitHeartbeat(x -> x.customMode() == CopterMode.GUIDED.number(), T);
        assertThat(flying.systemStatus()).isEqualTo(MavState.ACTIVE);
        setMode(g, CopterMode.AUTO);
        Heartbeat auto = g.awaitHeartbeat(x -> x.customMode() == CopterMode.AUTO.number(), T);
        assertThat(auto.baseMode() & MavModeFlag.AUTO_ENABLED).as("ArduCopter never sets AUTO_ENABLED").isZero();
        assertThat(auto.baseMode() & MavModeFlag.GUIDED_ENABLED).isNotZero();
        setMode(g, CopterMode.RTL);
        g.mark();
        Heartbeat landed = g.awaitHeartbeat(x -> (x.baseMode() & MavModeFlag.SAFETY_ARMED) == 0, Duration.ofSeconds(90));
        assertThat(landed.customMode()).isEqualTo(CopterMode.RTL.number());
        assertThat(landed.baseMode() & MavModeFlag.GUIDED_ENABLED).as("RTL disarmed runs no controller").isZero();
        assertThat(landed.systemStatus()).isEqualTo(MavState.STANDBY);
    }

    @Test
    void extendedSysStateFollowsTheLandDetectorAndIsSentOnlyWhenAsked() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        streams(g, 10);
        g.next(SysStatus.class, T);
        g.next(SysStatus.class, T);
        assertThat(g.all(ExtendedSysState.class)).as("4.7 streams it in no group").isEmpty();
        assertThat(g.commandAck(MavCmd.SET_MESSAGE_INTERVAL, ExtendedSysState.ID, 50_000)).isEqualTo(MavResult.ACCEPTED);
        assertThat(g.next(ExtendedSysState.class, T).vtolState()).as("MAV_VTOL_STATE_MC").isEqualTo(3);
        setMode(g, CopterMode.GUIDED);
        while (g.commandAck(MavCmd.COMPONENT_ARM_DISARM, 1) != MavResult.ACCEPTED) {
            g.next(SysStatus.class, T);
        }
        g.mark();
        assertThat(g.commandAck(MavCmd.NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 5)).isEqualTo(MavResult.ACCEPTED);
        GlobalPositionInt atCommand = g.next(GlobalPositionInt.class, T);
        ExtendedSysState off = g.next(ExtendedSysState.class, e -> e.landedState() != MavLandedState.ON_GROUND, T);
        assertThat(off.landedState()).isEqualTo(MavLandedState.TAKEOFF);
        GlobalPositionInt atOff = g.next(GlobalPositionInt.class, T);
        assertThat(atOff.timeBootMs() - atCommand.timeBootMs()).as("on the ground while spooling up")
                .isGreaterThanOrEqualTo(800);
        g.next(ExtendedSysState.class, e -> e.landedState() == MavLandedState.IN_AIR, T);
        setMode(g, CopterMode.LAND);
        g.next(ExtendedSysState.class, e -> e.landedState() == MavLandedState.LANDING, T);
        GlobalPositionInt touchdown = g.awaitPosition(p -> p.relativeAlt() < 200 && Math.abs(p.vz()) < 20, T);
        ExtendedSysState next = g.next(ExtendedSysState.class, e -> e.landedState() != MavLandedState.LANDING, T);
        assertThat(next.landedState()).as("LANDING goes straight to ON_GROUND").isEqualTo(MavLandedState.ON_GROUND);
        Heartbeat disarmed = g.awaitHeartbeat(x -> (x.baseMode() & MavModeFlag.SAFETY_ARMED) == 0, T);
        assertThat(disarmed).isNotNull();
        GlobalPositionInt atDisarm = g.next(GlobalPositionInt.class, T);
        assertThat(atDisarm.timeBootMs() - touchdown.timeBootMs()).as("SITL disarms ~2.5 s after touchdown")
                .isBetween(1800L, 3500L);
    }

    @Test
    void readBackKeepsWhatArduCopterStores() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        upload(g, shortMission());
        g.mark();
        g.send(new MissionRequestList(1, 1, 0));
        assertThat(g.next(MissionCount.class, T).count()).isEqualTo(5);
        g.send(new MissionRequestInt(1, 1, 0, 0));
        assertThat(g.next(MissionItemInt.class, i -> i.seq() == 0, T).current()).as("item 0 is not current").isZero();
        g.send(new MissionRequestInt(1, 1, 2, 0));
        MissionItemInt wp = g.next(MissionItemInt.class, i -> i.seq() == 2, T);
        assertThat(wp.param2()).as("ArduCopter does not keep a waypoint's acceptance radius").isZero();
        assertThat(wp.frame()).isEqualTo(MavFrame.GLOBAL_RELATIVE_ALT);
        g.send(new MissionRequestInt(1, 1, 3, 0));
        MissionItemInt speed = g.next(MissionItemInt.class, i -> i.seq() == 3, T);
        assertThat(speed.frame()).as("no location: frame 0").isEqualTo(MavFrame.GLOBAL);
        assertThat(speed.param2()).isEqualTo(5f);
    }

    @Test
    void modeHooksRefuseAsArduCopterDoes() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        takeoff(g, 10);
        g.mark();
        // SET_MODE is a message: 4.7 sends no COMMAND_ACK for it
        g.send(new SetMode(1, MavModeFlag.CUSTOM_MODE_ENABLED, CopterMode.BRAKE.number()));
        g.awaitHeartbeat(x -> x.customMode() == CopterMode.BRAKE.number(), T);
        assertThat(g.all(CommandAck.class)).noneMatch(a -> a.command() == SetMode.ID);
        assertThat(g.commandAck(MavCmd.DO_CHANGE_SPEED, 1, 4)).as("BRAKE has no navigation speed")
                .isEqualTo(MavResult.FAILED);
        setMode(g, CopterMode.GUIDED);
        assertThat(g.commandAck(MavCmd.DO_CHANGE_SPEED, 1, 4)).isEqualTo(MavResult.ACCEPTED);
        assertThat(g.commandAck(MavCmd.DO_CHANGE_SPEED, 1, 0)).as("speed must be above 0").isEqualTo(MavResult.DENIED);
        int textsBefore = g.all(Statustext.class).size();
        assertThat(g.commandAck(MavCmd.NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 20)).as("already flying")
                .isEqualTo(MavResult.FAILED);
        assertThat(g.all(Statustext.class)).as("ArduCopter refuses a take-off without a text").hasSize(textsBefore);
        g.mark();
        assertThat(g.commandAck(MavCmd.DO_SET_MODE, MavModeFlag.CUSTOM_MODE_ENABLED, 99)).isEqualTo(MavResult.FAILED);
        assertThat(g.awaitText("No such mode", T).text()).isEqualTo("No such mode 99");
        g.mark();
        assertThat(g.commandAck(MavCmd.REQUEST_MESSAGE, 9999)).isEqualTo(MavResult.FAILED);
        assertThat(g.commandAck(42428)).as("DO_SEND_BANNER").isEqualTo(MavResult.ACCEPTED);
        assertThat(g.awaitText("ArduCopter V4.7.0-dev", T).text()).isEqualTo("ArduCopter V4.7.0-dev (90700977)");
        g.awaitText("Frame: QUAD/PLUS", T);
    }
}
