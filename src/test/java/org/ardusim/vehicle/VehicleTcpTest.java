package org.ardusim.vehicle;

import static org.ardusim.vehicle.FleetHarness.T;
import static org.ardusim.vehicle.FleetHarness.eastOf;
import static org.ardusim.vehicle.FleetHarness.latE7;
import static org.ardusim.vehicle.FleetHarness.lonE7;
import static org.ardusim.vehicle.FleetHarness.northOf;
import static org.ardusim.vehicle.FleetHarness.setMode;
import static org.ardusim.vehicle.FleetHarness.streams;
import static org.ardusim.vehicle.FleetHarness.takeoff;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.net.ServerSocket;
import java.time.Duration;
import java.util.List;
import org.ardusim.mavlink.CopterMode;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mavlink.MavFrame;
import org.ardusim.mavlink.MavMissionResult;
import org.ardusim.mavlink.MavModeFlag;
import org.ardusim.mavlink.MavParamType;
import org.ardusim.mavlink.MavResult;
import org.ardusim.mavlink.MavlinkEncoder;
import org.ardusim.mavlink.messages.AutopilotVersion;
import org.ardusim.mavlink.messages.CommandAck;
import org.ardusim.mavlink.messages.GlobalPositionInt;
import org.ardusim.mavlink.messages.Heartbeat;
import org.ardusim.mavlink.messages.HomePosition;
import org.ardusim.mavlink.messages.MissionAck;
import org.ardusim.mavlink.messages.MissionClearAll;
import org.ardusim.mavlink.messages.MissionCount;
import org.ardusim.mavlink.messages.MissionItemInt;
import org.ardusim.mavlink.messages.MissionItemReached;
import org.ardusim.mavlink.messages.MissionRequest;
import org.ardusim.mavlink.messages.MissionRequestInt;
import org.ardusim.mavlink.messages.MissionRequestList;
import org.ardusim.mavlink.messages.MissionSetCurrent;
import org.ardusim.mavlink.messages.ParamRequestList;
import org.ardusim.mavlink.messages.ParamRequestRead;
import org.ardusim.mavlink.messages.ParamSet;
import org.ardusim.mavlink.messages.ParamValue;
import org.ardusim.mavlink.messages.RcChannelsOverride;
import org.ardusim.mavlink.messages.SetPositionTargetGlobalInt;
import org.ardusim.mavlink.messages.Statustext;
import org.ardusim.vehicle.param.ParamTable;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/** The embedded fleet seen from a ground station over real TCP sockets (speed-up 20). */
class VehicleTcpTest {
    private FleetHarness h;

    @BeforeEach
    void setUp() {
        h = new FleetHarness();
    }

    @AfterEach
    void tearDown() throws Exception {
        h.close();
    }

    @Test
    void heartbeatFlowsWithoutRequestAndTelemetryOnlyOnRequest() throws Exception {
        h.start(2, 20);
        TestGcs g = h.gcs(1);
        TestGcs.In hb = g.nextIn(Heartbeat.class, x -> true, T);
        Heartbeat b = (Heartbeat) hb.msg();
        assertThat(hb.sysId()).isEqualTo(2);
        assertThat(hb.version()).isEqualTo(2);
        assertThat(b.type()).isEqualTo(2);
        assertThat(b.autopilot()).isEqualTo(3);
        assertThat(b.customMode()).isEqualTo(CopterMode.STABILIZE.number());
        assertThat(b.baseMode() & MavModeFlag.CUSTOM_MODE_ENABLED).isNotZero();
        assertThat(b.baseMode() & MavModeFlag.SAFETY_ARMED).isZero();
        g.next(Heartbeat.class, T);
        g.next(Heartbeat.class, T);
        assertThat(g.all(GlobalPositionInt.class)).as("no position stream before a request").isEmpty();
        g.command(MavCmd.SET_MESSAGE_INTERVAL, GlobalPositionInt.ID, 250_000);
        g.next(GlobalPositionInt.class, T);
        g.mark();
        g.command(MavCmd.REQUEST_MESSAGE, AutopilotVersion.ID);
        AutopilotVersion av = g.next(AutopilotVersion.class, T);
        assertThat(av.capabilities()).as("ArduCopter SITL 4.7's capability bits with TERRAIN_ENABLE 0")
                .isEqualTo(0xf9efL);
        g.send(new ParamSet(2, 1, "TERRAIN_ENABLE", 1, MavParamType.INT8));
        g.next(ParamValue.class, p -> p.paramId().equals("TERRAIN_ENABLE"), T);
        g.mark();
        g.command(MavCmd.REQUEST_MESSAGE, AutopilotVersion.ID);
        assertThat(g.next(AutopilotVersion.class, T).capabilities()).as("and with terrain enabled").isEqualTo(0xfbefL);
    }

    @Test
    void homePositionIsOnlySentOnceAHomeExistsAsArduPilotDoes() throws Exception {
        try (Fleet f = Fleet.start(FleetConfig.of(1).withBasePort(0).withGpsLockDelayS(3600));
                TestGcs g = new TestGcs(f.port(0))) {
            g.next(Heartbeat.class, T);
            assertThat(g.commandAck(MavCmd.GET_HOME_POSITION)).isEqualTo(MavResult.FAILED);
            assertThat(g.commandAck(MavCmd.REQUEST_MESSAGE, HomePosition.ID)).isEqualTo(MavResult.ACCEPTED);
            // the vehicle answers in order: once this arrives, a HOME_POSITION for the request above would have too
            g.command(MavCmd.REQUEST_MESSAGE, AutopilotVersion.ID);
            g.next(AutopilotVersion.class, T);
            assertThat(g.all(HomePosition.class)).as("no home before GPS lock").isEmpty();
        }
    }

    @Test
    void armTakeOffGotoAndLand() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        takeoff(g, 10);
        g.mark();
        g.send(new SetPositionTargetGlobalInt(0, 1, 1, MavFrame.GLOBAL_RELATIVE_ALT_INT, 0b110111111000,
                latE7(40), lonE7(30), 15, 0, 0, 0, 0, 0, 0, 0, 0));
        GlobalPositionInt p = g.awaitPosition(q -> Math.hypot(northOf(q) - 40, eastOf(q) - 30) < 0.5
                && Math.abs(q.relativeAlt() - 15000) < 500 && Math.hypot(q.vx(), q.vy()) < 30, T);
        assertThat(p.relativeAlt()).isBetween(14_000, 16_000);
        setMode(g, CopterMode.LAND);
        g.awaitHeartbeat(x -> (x.baseMode() & MavModeFlag.SAFETY_ARMED) == 0, Duration.ofSeconds(60));
        List<GlobalPositionInt> seen = g.all(GlobalPositionInt.class);   // one copy: telemetry keeps arriving
        GlobalPositionInt last = seen.get(seen.size() - 1);
        assertThat(last.relativeAlt()).isLessThan(200);
        assertThat(Math.hypot(northOf(last) - 40, eastOf(last) - 30)).isLessThan(1.0);
    }

    @Test
    void everySupportedModeIsEnteredAndOthersRefused() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        takeoff(g, 10);
        g.send(new RcChannelsOverride(1, 1, 1500, 1500, 1500, 1500, 0, 0, 0, 0,
                0, 0, 0, 0, 0, 0, 0, 0, 0, 0));
        for (CopterMode m : List.of(CopterMode.LOITER, CopterMode.ALT_HOLD, CopterMode.BRAKE, CopterMode.GUIDED,
                CopterMode.STABILIZE, CopterMode.RTL, CopterMode.LAND)) {
            setMode(g, m);
        }
        g.mark();
        assertThat(g.commandAck(MavCmd.DO_SET_MODE, MavModeFlag.CUSTOM_MODE_ENABLED, CopterMode.ACRO.number()))
                .isEqualTo(MavResult.FAILED);
        assertThat(g.awaitText("Mode change to ACRO failed", T).text()).contains("not supported");
        // in flight, AUTO without a mission is refused with ArduCopter's words
        g.mark();
        assertThat(g.commandAck(MavCmd.DO_SET_MODE, MavModeFlag.CUSTOM_MODE_ENABLED, CopterMode.AUTO.number()))
                .isEqualTo(MavResult.FAILED);
        g.awaitText("Mode change to AUTO failed: init failed", T);
    }

    @Test
    void unknownCommandIsAckedUnsupported() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        assertThat(g.commandAck(31_337)).isEqualTo(MavResult.UNSUPPORTED);
        assertThat(g.commandAck(MavCmd.PREFLIGHT_REBOOT_SHUTDOWN, 1)).isEqualTo(MavResult.UNSUPPORTED);
        CommandAck a = g.all(CommandAck.class).get(0);
        assertThat(a.targetSystem()).as("ACK addressed to the asker").isEqualTo(255);
        assertThat(a.targetComponent()).isEqualTo(190);
    }

    @Test
    void parametersListSetAndGet() throws Exception {
        h.start(2, 20);
        TestGcs g = h.gcs(1);
        int n = ParamTable.standard().size();
        g.send(new ParamRequestList(2, 1));
        long deadline = System.nanoTime() + T.toNanos();
        while (g.all(ParamValue.class).size() < n) {
            g.next(ParamValue.class, T);
            assertThat(System.nanoTime()).isLessThan(deadline);
        }
        List<ParamValue> all = g.all(ParamValue.class);
        assertThat(all).hasSize(n);
        assertThat(all).allMatch(p -> p.paramCount() == n);
        assertThat(all.stream().map(ParamValue::paramIndex).distinct().count()).isEqualTo(n);
        ParamValue sys = all.stream().filter(p -> p.paramId().equals("MAV_SYSID")).findFirst().orElseThrow();
        assertThat(sys.paramValue()).isEqualTo(2f);
        ParamValue wp = all.stream().filter(p -> p.paramId().equals("WPNAV_SPEED")).findFirst().orElseThrow();
        assertThat(wp.paramValue()).isEqualTo(1000f);

        g.mark();
        g.send(new ParamSet(2, 1, "WPNAV_SPEED", 750, 9));
        assertThat(g.next(ParamValue.class, p -> p.paramId().equals("WPNAV_SPEED"), T).paramValue()).isEqualTo(750f);
        g.send(new ParamRequestRead(2, 1, "WPNAV_SPEED", -1));
        ParamValue byName = g.next(ParamValue.class, p -> p.paramId().equals("WPNAV_SPEED"), T);
        assertThat(byName.paramValue()).isEqualTo(750f);
        assertThat(byName.paramIndex()).as("ArduPilot answers a read by name with index -1").isEqualTo(65535);
        g.send(new ParamRequestRead(2, 1, "", wp.paramIndex()));
        ParamValue byIndex = g.next(ParamValue.class, p -> p.paramIndex() == wp.paramIndex(), T);
        assertThat(byIndex.paramId()).isEqualTo("WPNAV_SPEED");
        assertThat(byIndex.paramValue()).isEqualTo(750f);
        g.mark();
        g.send(new ParamRequestRead(2, 1, "SYSID_THISMAV", -1));
        g.send(new ParamRequestRead(2, 1, "MAV_SYSID", -1));
        assertThat(g.next(ParamValue.class, T).paramId()).as("4.7 has no SYSID_THISMAV: only MAV_SYSID answers")
                .isEqualTo("MAV_SYSID");
    }

    @Test
    void outOfRangeParameterIsRejectedAndOldValueEchoed() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        g.send(new ParamSet(1, 1, "ANGLE_MAX", 20_000, 4));
        g.awaitText("out of range", T);
        assertThat(g.next(ParamValue.class, p -> p.paramId().equals("ANGLE_MAX"), T).paramValue()).isEqualTo(3000f);
        g.mark();
        g.send(new ParamSet(1, 1, "WPNAV_SPEED", Float.NaN, 9));
        g.send(new ParamRequestRead(1, 1, "WPNAV_SPEED", -1));
        ParamValue after = g.next(ParamValue.class, T);
        assertThat(after.paramIndex()).as("NaN is ignored without an answer: the first reply is the read's")
                .isEqualTo(65535);
        assertThat(after.paramValue()).isEqualTo(1000f);
    }

    private void upload(TestGcs g, List<MissionItemInt> items) throws IOException {
        g.mark();
        g.send(new MissionCount(1, 1, items.size(), 0));
        for (int i = 0; i < items.size(); i++) {
            final int seq = i;
            g.next(MissionRequest.class, r -> r.seq() == seq, T);
            g.send(items.get(i));
        }
        assertThat(g.next(MissionAck.class, T).type()).isEqualTo(MavMissionResult.ACCEPTED);
    }

    private static MissionItemInt wp(int seq, int cmd, double north, double east, float alt, float p1) {
        return new MissionItemInt(1, 1, seq, MavFrame.GLOBAL_RELATIVE_ALT_INT, cmd, 0, 1, p1, 0, 0, 0,
                latE7(north), lonE7(east), alt, 0);
    }

    private static List<MissionItemInt> squareMission() {
        return List.of(wp(0, MavCmd.NAV_WAYPOINT, 0, 0, 0, 0),
                wp(1, MavCmd.NAV_TAKEOFF, 0, 0, 10, 0),
                wp(2, MavCmd.NAV_WAYPOINT, 30, 0, 10, 0),
                new MissionItemInt(1, 1, 3, MavFrame.MISSION, MavCmd.DO_CHANGE_SPEED, 0, 1, 1, 5, -1, 0, 0, 0, 0, 0),
                wp(4, MavCmd.NAV_WAYPOINT, 30, 30, 12, 0),
                wp(5, MavCmd.NAV_WAYPOINT, 0, 30, 12, 1),
                wp(6, MavCmd.NAV_RETURN_TO_LAUNCH, 0, 0, 0, 0));
    }

    @Test
    void missionUploadDownloadAndClear() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        List<MissionItemInt> items = squareMission();
        upload(g, items);
        g.mark();
        g.send(new MissionRequestList(1, 1, 0));
        assertThat(g.next(MissionCount.class, T).count()).isEqualTo(items.size());
        for (int i = 1; i < items.size(); i++) {
            g.send(new MissionRequestInt(1, 1, i, 0));
            final int seq = i;
            MissionItemInt got = g.next(MissionItemInt.class, x -> x.seq() == seq, T);
            assertThat(got.command()).isEqualTo(items.get(i).command());
            // as ArduCopter: commands without a location (RTL, DO_CHANGE_SPEED) come back at 0, 0, 0
            boolean located = got.command() != MavCmd.NAV_RETURN_TO_LAUNCH && got.command() != MavCmd.DO_CHANGE_SPEED;
            assertThat(got.x()).isEqualTo(located ? items.get(i).x() : 0);
            assertThat(got.y()).isEqualTo(located ? items.get(i).y() : 0);
            assertThat(got.z()).isEqualTo(located ? items.get(i).z() : 0);
            assertThat(got.param2()).isEqualTo(items.get(i).param2());
        }
        // legacy float download of item 2
        g.send(new MissionRequest(1, 1, 2, 0));
        org.ardusim.mavlink.messages.MissionItem legacy = g.next(org.ardusim.mavlink.messages.MissionItem.class, T);
        assertThat(legacy.x()).isCloseTo((float) (items.get(2).x() / 1e7), org.assertj.core.data.Offset.offset(1e-5f));
        // item 0 is home
        g.send(new MissionRequestInt(1, 1, 0, 0));
        MissionItemInt home = g.next(MissionItemInt.class, x -> x.seq() == 0, T);
        assertThat(home.x()).isEqualTo(latE7(0));
        g.mark();
        g.send(new MissionClearAll(1, 1, 0));
        assertThat(g.next(MissionAck.class, T).type()).isEqualTo(MavMissionResult.ACCEPTED);
        g.send(new MissionRequestList(1, 1, 0));
        assertThat(g.next(MissionCount.class, T).count()).isEqualTo(1);
    }

    @Test
    void missionItemOutOfSequenceIsRefusedAndTheUploadGoesOn() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        List<MissionItemInt> items = squareMission();
        g.send(new MissionCount(1, 1, items.size(), 0));
        g.next(MissionRequest.class, r -> r.seq() == 0, T);
        g.send(items.get(0));
        g.next(MissionRequest.class, r -> r.seq() == 1, T);
        g.mark();
        g.send(items.get(3)); // skips ahead: ArduPilot answers INVALID_SEQUENCE and keeps waiting for item 1
        assertThat(g.next(MissionAck.class, T).type()).isEqualTo(MavMissionResult.INVALID_SEQUENCE);
        g.next(MissionRequest.class, r -> r.seq() == 1, T); // repeated after a second
        for (int i = 1; i < items.size(); i++) {
            final int seq = i;
            if (i > 1) {
                g.next(MissionRequest.class, r -> r.seq() == seq, T);
            }
            g.send(items.get(i));
        }
        assertThat(g.next(MissionAck.class, a -> a.type() == MavMissionResult.ACCEPTED, T)).isNotNull();
        // a bad command aborts the upload with UNSUPPORTED
        g.mark();
        g.send(new MissionCount(1, 1, 2, 0));
        g.next(MissionRequest.class, r -> r.seq() == 0, T);
        g.send(items.get(0));
        g.next(MissionRequest.class, r -> r.seq() == 1, T);
        g.send(new MissionItemInt(1, 1, 1, MavFrame.GLOBAL_RELATIVE_ALT_INT, 31_000, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0));
        assertThat(g.next(MissionAck.class, T).type()).isEqualTo(MavMissionResult.UNSUPPORTED);
        g.mark();
        g.send(new MissionRequestList(1, 1, 0));
        assertThat(g.next(MissionCount.class, T).count()).as("old mission kept").isEqualTo(items.size());
    }

    @Test
    void autoMissionReportsEveryItemAndLandsAtHome() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        upload(g, squareMission());
        takeoff(g, 10);
        g.send(new MissionSetCurrent(1, 1, 2));
        setMode(g, CopterMode.AUTO);
        // as ArduCopter: waypoint 2 and the DO_CHANGE_SPEED after it complete in one step, only 3 is reported
        for (int seq : new int[] {3, 4, 5}) {
            g.next(MissionItemReached.class, r -> r.seq() == seq, Duration.ofSeconds(60));
        }
        g.awaitHeartbeat(x -> (x.baseMode() & MavModeFlag.SAFETY_ARMED) == 0, Duration.ofSeconds(60));
        List<GlobalPositionInt> ps = g.all(GlobalPositionInt.class);
        GlobalPositionInt last = ps.get(ps.size() - 1);
        assertThat(Math.hypot(northOf(last), eastOf(last))).isLessThan(1.5);
        assertThat(last.relativeAlt()).isLessThan(200);
        // as ArduCopter (confirmed on SITL 4.7): the DO_CHANGE_SPEED after item 2 runs when item 2 is reached, half
        // way through its corner, so the second leg (already accelerating) can only be cut short; the third leg is
        // planned at 5 m/s (its own S-curve would peak at 5.8 m/s on 30 m)
        double maxThirdLeg = ps.stream().filter(p -> eastOf(p) > 28 && northOf(p) > 5 && northOf(p) < 25)
                .mapToDouble(p -> Math.hypot(p.vx(), p.vy()) / 100.0).max().orElse(0);
        assertThat(maxThirdLeg).isBetween(4.0, 5.1);
        assertThat(g.all(Statustext.class)).anyMatch(s -> s.text().equals("Reached command #2"));
    }

    @Test
    void rtlClimbsReturnsAndDisarms() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        takeoff(g, 5);
        g.send(new SetPositionTargetGlobalInt(0, 1, 1, MavFrame.GLOBAL_RELATIVE_ALT_INT, 0b110111111000,
                latE7(60), lonE7(0), 5, 0, 0, 0, 0, 0, 0, 0, 0));
        g.awaitPosition(q -> northOf(q) > 55, T);
        setMode(g, CopterMode.RTL);
        g.awaitPosition(q -> q.relativeAlt() > 14_500, T);
        g.awaitHeartbeat(x -> (x.baseMode() & MavModeFlag.SAFETY_ARMED) == 0, Duration.ofSeconds(90));
        List<GlobalPositionInt> ps = g.all(GlobalPositionInt.class);
        GlobalPositionInt last = ps.get(ps.size() - 1);
        assertThat(Math.hypot(northOf(last), eastOf(last))).isLessThan(1.0);
        assertThat(ps.stream().mapToInt(GlobalPositionInt::relativeAlt).max().orElse(0)).isBetween(14_500, 15_600);
    }

    @Test
    void windDriftsAltHoldButLoiterHoldsPosition() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        takeoff(g, 10);
        g.send(new ParamSet(1, 1, "SIM_WIND_SPD", 5, 9));
        g.send(new ParamSet(1, 1, "SIM_WIND_DIR", 180, 9)); // from the south: drifts north
        g.send(new RcChannelsOverride(1, 1, 1500, 1500, 1500, 1500, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0));
        setMode(g, CopterMode.LOITER);
        g.mark();
        // hold against the wind for 10 simulated seconds (~0.5 s wall): keep the override alive meanwhile
        GlobalPositionInt start = g.next(GlobalPositionInt.class, T);
        GlobalPositionInt p = start;
        while (p.timeBootMs() < start.timeBootMs() + 10_000) {
            g.send(new RcChannelsOverride(1, 1, 1500, 1500, 1500, 1500, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0));
            p = g.next(GlobalPositionInt.class, T);
        }
        assertThat(Math.hypot(northOf(p) - northOf(start), eastOf(p) - eastOf(start))).as("LOITER holds").isLessThan(1.5);
        setMode(g, CopterMode.ALT_HOLD);
        start = g.next(GlobalPositionInt.class, T);
        p = start;
        while (p.timeBootMs() < start.timeBootMs() + 10_000) {
            g.send(new RcChannelsOverride(1, 1, 1500, 1500, 1500, 1500, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0));
            p = g.next(GlobalPositionInt.class, T);
        }
        assertThat(northOf(p) - northOf(start)).as("ALT_HOLD drifts downwind").isGreaterThan(10);
        assertThat(Math.abs(p.relativeAlt() - start.relativeAlt())).as("altitude held").isLessThan(1000);
    }

    @Test
    void loiterThrottleMidHoldsAndLowDescends() throws Exception {
        // speed-up 5, not 20: an RC override lapses after RC_OVERRIDE_TIME (3 s of vehicle time), which at 20x is
        // 0.15 s of wall time — less than a loaded machine may keep this test's thread waiting
        h.start(1, 5);
        TestGcs g = h.gcs(0);
        takeoff(g, 15);
        g.awaitPosition(q -> q.relativeAlt() > 14_900 && Math.abs(q.vz()) < 5, T);
        g.send(new RcChannelsOverride(1, 1, 1500, 1500, 1500, 1500, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0));
        setMode(g, CopterMode.LOITER);
        GlobalPositionInt start = g.next(GlobalPositionInt.class, T);
        GlobalPositionInt p = start;
        while (p.timeBootMs() < start.timeBootMs() + 5_000) {
            g.send(new RcChannelsOverride(1, 1, 1500, 1500, 1500, 1500, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0));
            p = g.next(GlobalPositionInt.class, T);
        }
        assertThat(Math.abs(p.relativeAlt() - start.relativeAlt())).isLessThan(300);
        start = p;
        while (p.timeBootMs() < start.timeBootMs() + 5_000) {
            g.send(new RcChannelsOverride(1, 1, 1500, 1500, 1100, 1500, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0));
            p = g.next(GlobalPositionInt.class, T);
        }
        assertThat(start.relativeAlt() - p.relativeAlt()).as("low throttle descends").isGreaterThan(5000);
    }

    @Test
    void batteryFailsafeTriggersRtl() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        g.send(new ParamSet(1, 1, "BATT_FS_LOW_ACT", 2, 2));
        g.send(new ParamSet(1, 1, "BATT_LOW_MAH", 3250, 9));
        takeoff(g, 10);
        g.awaitText("Battery 1 is low", Duration.ofSeconds(60));
        g.awaitHeartbeat(x -> x.customMode() == CopterMode.RTL.number(), T);
    }

    @Test
    void doRepositionAndGuidedMissionItemFlyToTheGivenPoint() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        takeoff(g, 10);
        g.mark();
        g.send(new org.ardusim.mavlink.messages.CommandInt(1, 1, MavFrame.GLOBAL_RELATIVE_ALT_INT, MavCmd.DO_REPOSITION,
                0, 0, -1, 0, 0, Float.NaN, latE7(-25), lonE7(10), 12));
        assertThat(g.next(CommandAck.class, a -> a.command() == MavCmd.DO_REPOSITION, T).result())
                .isEqualTo(MavResult.ACCEPTED);
        g.awaitPosition(q -> Math.hypot(northOf(q) + 25, eastOf(q) - 10) < 0.5 && Math.abs(q.relativeAlt() - 12000) < 300, T);
        g.mark();
        g.send(new MissionItemInt(1, 1, 0, MavFrame.GLOBAL_RELATIVE_ALT_INT, MavCmd.NAV_WAYPOINT, 2, 1, 0, 0, 0, 0,
                latE7(5), lonE7(5), 8, 0));
        assertThat(g.next(MissionAck.class, T).type()).isEqualTo(MavMissionResult.ACCEPTED);
        g.awaitPosition(q -> Math.hypot(northOf(q) - 5, eastOf(q) - 5) < 0.5 && Math.abs(q.relativeAlt() - 8000) < 300, T);
        // outside GUIDED, DO_REPOSITION without the change-mode flag is denied
        setMode(g, CopterMode.LOITER);
        g.mark();
        g.send(new org.ardusim.mavlink.messages.CommandInt(1, 1, MavFrame.GLOBAL_RELATIVE_ALT_INT, MavCmd.DO_REPOSITION,
                0, 0, -1, 0, 0, Float.NaN, latE7(0), lonE7(0), 10));
        assertThat(g.next(CommandAck.class, a -> a.command() == MavCmd.DO_REPOSITION, T).result())
                .isEqualTo(MavResult.DENIED);
    }

    @Test
    void radioLossTriggersRtlWhenFsThrEnableIsSet() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        takeoff(g, 10);
        g.send(new ParamSet(1, 1, "SIM_RC_FAIL", 1, 2));
        g.awaitText("Radio Failsafe", T);
        Heartbeat hb = g.awaitHeartbeat(x -> x.customMode() == CopterMode.RTL.number(), T);
        assertThat(hb.systemStatus()).isEqualTo(org.ardusim.mavlink.MavState.CRITICAL);
        g.send(new ParamSet(1, 1, "SIM_RC_FAIL", 0, 2));
        g.awaitText("Radio Failsafe Cleared", T);
    }

    @Test
    void guidedVelocityTargetStopsAfterGuidTimeout() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        takeoff(g, 10);
        g.send(new org.ardusim.mavlink.messages.SetPositionTargetLocalNed(0, 1, 1, MavFrame.LOCAL_NED, 0b110111000111,
                0, 0, 0, 3, 0, 0, 0, 0, 0, 0, 0));
        GlobalPositionInt moving = g.awaitPosition(q -> q.vx() > 280, T);
        // no further updates: after GUID_TIMEOUT (3 s) the vehicle stops, having covered roughly 3 s × 3 m/s
        GlobalPositionInt stopped = g.awaitPosition(q -> q.timeBootMs() > moving.timeBootMs() + 3000
                && Math.abs(q.vx()) < 10 && Math.abs(q.vy()) < 10, T);
        assertThat(northOf(stopped)).isBetween(8.0, 20.0);
    }

    @Test
    void garbageBytesAreIgnored() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        byte[] junk = new byte[5000];
        new java.util.Random(7).nextBytes(junk);
        for (int i = 0; i < junk.length; i += 97) {
            junk[i] = (byte) 0xFD; // plenty of false frame starts
        }
        g.sendRaw(junk);
        assertThat(g.commandAck(MavCmd.DO_SET_MODE, MavModeFlag.CUSTOM_MODE_ENABLED, CopterMode.ALT_HOLD.number()))
                .isEqualTo(MavResult.ACCEPTED);
        g.next(Heartbeat.class, h2 -> h2.customMode() == CopterMode.ALT_HOLD.number(), T);
    }

    @Test
    void connectionClosedMidUploadLeavesVehicleUnharmed() throws Exception {
        h.start(1, 20);
        TestGcs a = h.gcs(0);
        upload(a, squareMission());
        a.send(new MissionCount(1, 1, 4, 0));
        a.next(MissionRequest.class, r -> r.seq() == 0, T);
        a.send(squareMission().get(0));
        a.next(MissionRequest.class, r -> r.seq() == 1, T);
        a.close();
        TestGcs b = h.gcs(0);
        b.next(Heartbeat.class, T);
        b.send(new MissionRequestList(1, 1, 0));
        assertThat(b.next(MissionCount.class, T).count()).as("old mission intact").isEqualTo(7);
        // an item without an upload in progress is refused, a new upload works
        b.mark();
        b.send(squareMission().get(2));
        assertThat(b.next(MissionAck.class, T).type()).isEqualTo(MavMissionResult.ERROR);
        upload(b, squareMission().subList(0, 3));
        takeoff(b, 5);
    }

    @Test
    void mavlink1PeerIsAnsweredInMavlink1() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        g.useV1(true);
        g.mark();
        g.command(MavCmd.DO_SET_MODE, MavModeFlag.CUSTOM_MODE_ENABLED, CopterMode.LOITER.number());
        TestGcs.In ack = g.nextIn(CommandAck.class, x -> true, T);
        assertThat(ack.version()).isEqualTo(1);
    }

    @Test
    void portInUseIsReportedByNumber() throws Exception {
        try (ServerSocket taken = new ServerSocket(0, 1, java.net.InetAddress.getByName("127.0.0.1"))) {
            int port = taken.getLocalPort();
            assertThatThrownBy(() -> Fleet.start(FleetConfig.of(1).withBasePort(port)))
                    .isInstanceOf(IOException.class).hasMessageContaining(":" + port).hasMessageContaining("in use");
        }
    }

    @Test
    void armingIsRefusedWithReasonInLand() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        g.awaitText("EKF3 IMU0 is using GPS", T); // ready: the pre-arm checks pass, the arm checks come next
        setMode(g, CopterMode.LAND);
        assertThat(g.commandAck(MavCmd.COMPONENT_ARM_DISARM, 1)).isEqualTo(MavResult.FAILED);
        assertThat(g.awaitText("Mode not armable", T).text()).isEqualTo("Arm: Mode not armable");
        // armed on the ground without take-off: disarms by itself after DISARM_DELAY
        long deadline = System.nanoTime() + T.toNanos();
        while (g.commandAck(MavCmd.DO_SET_MODE, MavModeFlag.CUSTOM_MODE_ENABLED, CopterMode.GUIDED.number())
                != MavResult.ACCEPTED) {
            assertThat(System.nanoTime()).isLessThan(deadline);
        }
        while (g.commandAck(MavCmd.COMPONENT_ARM_DISARM, 1) != MavResult.ACCEPTED) {
            assertThat(System.nanoTime()).isLessThan(deadline);
        }
        g.awaitHeartbeat(x -> (x.baseMode() & MavModeFlag.SAFETY_ARMED) != 0, T);
        g.awaitHeartbeat(x -> (x.baseMode() & MavModeFlag.SAFETY_ARMED) == 0, T);
    }

    @SuppressWarnings("unused")
    private static byte[] frame(org.ardusim.mavlink.MavlinkMessage m) {
        return MavlinkEncoder.toBytes(m, 0, 255, 190);
    }
}
