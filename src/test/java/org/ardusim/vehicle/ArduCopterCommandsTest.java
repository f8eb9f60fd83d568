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
import java.util.List;
import org.ardusim.mavlink.CopterMode;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mavlink.MavFrame;
import org.ardusim.mavlink.MavLandedState;
import org.ardusim.mavlink.MavMissionResult;
import org.ardusim.mavlink.MavModeFlag;
import org.ardusim.mavlink.MavParamType;
import org.ardusim.mavlink.MavResult;
import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.messages.CommandAck;
import org.ardusim.mavlink.messages.ExtendedSysState;
import org.ardusim.mavlink.messages.GlobalPositionInt;
import org.ardusim.mavlink.messages.Heartbeat;
import org.ardusim.mavlink.messages.MissionAck;
import org.ardusim.mavlink.messages.MissionCount;
import org.ardusim.mavlink.messages.MissionCurrent;
import org.ardusim.mavlink.messages.MissionItemInt;
import org.ardusim.mavlink.messages.MissionItemReached;
import org.ardusim.mavlink.messages.MissionRequest;
import org.ardusim.mavlink.messages.ParamSet;
import org.ardusim.mavlink.messages.ParamValue;
import org.ardusim.mavlink.messages.RcChannelsOverride;
import org.ardusim.mavlink.messages.Statustext;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/**
 * Commands answered as ArduCopter 4.7 answers them (GCS_Common.cpp, GCS_MAVLink_Copter.cpp, mode.cpp, takeoff.cpp),
 * each checked on SITL by scripts/conformance: MAV_CMD_DO_SET_MISSION_CURRENT, MAV_CMD_RUN_PREARM_CHECKS,
 * MISSION_START with a first item, CONDITION_YAW as a command, and the user take-off of ALT_HOLD and LOITER.
 */
class ArduCopterCommandsTest {
    private FleetHarness h;

    @BeforeEach
    void setUp() {
        h = new FleetHarness();
    }

    @AfterEach
    void tearDown() throws Exception {
        h.close();
    }

    private static MissionItemInt wp(int seq, int cmd, double north, float alt) {
        int frame = seq == 0 ? MavFrame.GLOBAL : MavFrame.GLOBAL_RELATIVE_ALT_INT;
        boolean here = seq != 0 && north == 0;
        return new MissionItemInt(1, 1, seq, frame, cmd, 0, 1, 0, 0, 0, 0, here ? 0 : latE7(north),
                here ? 0 : (int) Math.round(LON * 1e7), alt, 0);
    }

    /** Home, take-off to 10 m, a waypoint 80 m north, a DO_CHANGE_SPEED, a waypoint 30 m north, RTL. */
    private static List<MissionItemInt> mission() {
        return List.of(wp(0, MavCmd.NAV_WAYPOINT, 0, 10), wp(1, MavCmd.NAV_TAKEOFF, 0, 10),
                wp(2, MavCmd.NAV_WAYPOINT, 80, 10),
                new MissionItemInt(1, 1, 3, MavFrame.MISSION, MavCmd.DO_CHANGE_SPEED, 0, 1, 1, 5, -1, 0, 0, 0, 0, 0),
                wp(4, MavCmd.NAV_WAYPOINT, 30, 10), wp(5, MavCmd.NAV_RETURN_TO_LAUNCH, 0, 0));
    }

    private static void upload(TestGcs g, List<MissionItemInt> items) throws IOException {
        g.mark();
        g.send(new MissionCount(1, 1, items.size(), 0));
        for (int i = 0; i < items.size(); i++) {
            final int seq = i;
            g.next(MissionRequest.class, r -> r.seq() == seq, T);
            g.send(items.get(i));
        }
        assertThat(g.next(MissionAck.class, T).type()).isEqualTo(MavMissionResult.ACCEPTED);
    }

    /** The first message of a type received after the COMMAND_ACK of {@code command} (null if none). */
    private static <M extends MavlinkMessage> M firstAfterAck(TestGcs g, int command, Class<M> type) {
        List<MavlinkMessage> all = g.received();
        int ack = -1;
        for (int i = all.size() - 1; i >= 0; i--) {
            if (all.get(i) instanceof CommandAck a && a.command() == command) {
                ack = i;
                break;
            }
        }
        assertThat(ack).as("a COMMAND_ACK for " + command).isNotNegative();
        for (int i = ack + 1; i < all.size(); i++) {
            if (type.isInstance(all.get(i))) {
                return type.cast(all.get(i));
            }
        }
        return null;
    }

    private static void setParam(TestGcs g, String name, float value) throws IOException {
        g.mark();
        g.send(new ParamSet(1, 1, name, value, MavParamType.REAL32));
        g.next(ParamValue.class, p -> p.paramId().equals(name), T);
    }

    private static void throttle(TestGcs g, int pwm) throws IOException {
        g.send(new RcChannelsOverride(1, 1, 65535, 65535, pwm, 65535, 65535, 65535, 65535, 65535, 0, 0, 0, 0, 0, 0,
                0, 0, 0, 0));
    }

    private static void armWhenReady(TestGcs g) throws IOException {
        long deadline = System.nanoTime() + T.toNanos();
        while (g.commandAck(MavCmd.COMPONENT_ARM_DISARM, 1) != MavResult.ACCEPTED) {
            assertThat(System.nanoTime()).as("armed before the deadline").isLessThan(deadline);
            g.next(Heartbeat.class, T);
        }
    }

    @Test
    void setMissionCurrentIsDeniedForAMissingItemAndFollowedByMissionCurrentWhenAccepted() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        assertThat(g.commandAck(MavCmd.DO_SET_MISSION_CURRENT, 0)).as("no mission: FAILED").isEqualTo(MavResult.FAILED);
        assertThat(g.commandAck(MavCmd.DO_SET_MISSION_CURRENT, 1)).as("no item 1").isEqualTo(MavResult.DENIED);
        upload(g, mission());
        assertThat(g.commandAck(MavCmd.DO_SET_MISSION_CURRENT, 4)).isEqualTo(MavResult.ACCEPTED);
        g.next(MissionCurrent.class, m -> m.seq() == 4, T);
        MissionCurrent mc = firstAfterAck(g, MavCmd.DO_SET_MISSION_CURRENT, MissionCurrent.class);
        assertThat(mc).as("MISSION_CURRENT comes after the ACK").isNotNull();
        assertThat(mc.seq()).isEqualTo(4);
        assertThat(mc.missionState()).as("stopped there: NOT_STARTED").isEqualTo(2);
        assertThat(g.commandAck(MavCmd.DO_SET_MISSION_CURRENT, 6)).isEqualTo(MavResult.DENIED);
        assertThat(g.commandAck(MavCmd.DO_SET_MISSION_CURRENT, 0)).isEqualTo(MavResult.ACCEPTED);
        g.next(MissionCurrent.class, T);
        assertThat(firstAfterAck(g, MavCmd.DO_SET_MISSION_CURRENT, MissionCurrent.class).seq())
                .as("0 restarts at the first item, and MISSION_CURRENT says so").isEqualTo(1);
    }

    @Test
    void setMissionCurrentInAutoFliesToThatItemAndTheRtlAtTheEndIsReached() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        streams(g, 10);
        upload(g, mission());
        takeoff(g, 10);
        setMode(g, CopterMode.AUTO);
        g.awaitText("Mission: 2 WP", T);
        g.mark();
        assertThat(g.commandAck(MavCmd.DO_SET_MISSION_CURRENT, 4)).isEqualTo(MavResult.ACCEPTED);
        g.awaitText("Mission: 4 WP", T);
        g.awaitText("Reached command #4", Duration.ofSeconds(60));
        // ArduCopter's verify_RTL: the RTL item is reached once landed at ground idle; then the mission is over
        g.next(MissionItemReached.class, r -> r.seq() == 5, Duration.ofSeconds(90));
        g.awaitHeartbeat(x -> (x.baseMode() & MavModeFlag.SAFETY_ARMED) == 0, T);
        assertThat(g.all(MissionItemReached.class).stream().map(MissionItemReached::seq)).doesNotContain(2);
        g.mark();
        MissionCurrent after = g.next(MissionCurrent.class, T);
        assertThat(after.missionState()).as("COMPLETE after the RTL landed").isEqualTo(5);
    }

    @Test
    void setMissionCurrentInAutoOnATrailingDoCommandFailsAndEndsTheMission() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        streams(g, 10);
        upload(g, List.of(wp(0, MavCmd.NAV_WAYPOINT, 0, 10), wp(1, MavCmd.NAV_TAKEOFF, 0, 10),
                wp(2, MavCmd.NAV_WAYPOINT, 80, 10),
                new MissionItemInt(1, 1, 3, MavFrame.MISSION, MavCmd.DO_CHANGE_SPEED, 0, 1, 1, 5, -1, 0, 0, 0, 0, 0)));
        takeoff(g, 10);
        setMode(g, CopterMode.AUTO);
        g.awaitText("Mission: 2 WP", T);
        assertThat(g.commandAck(MavCmd.DO_SET_MISSION_CURRENT, 3))
                .as("AP_Mission: nothing to fly from item 3, FAILED").isEqualTo(MavResult.FAILED);
        g.mark();
        assertThat(g.next(MissionCurrent.class, T).missionState()).as("and the mission is COMPLETE").isEqualTo(5);
        assertThat(g.all(MissionItemReached.class).stream().map(MissionItemReached::seq)).doesNotContain(2);
    }

    @Test
    void setMissionCurrentWithResetStartsTheMissionEvenOutsideAuto() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        upload(g, mission());
        g.mark();
        assertThat(g.commandAck(MavCmd.DO_SET_MISSION_CURRENT, 1, 1)).isEqualTo(MavResult.ACCEPTED);
        assertThat(g.awaitText("Mission: ", T).text()).isEqualTo("Mission: 1 Takeoff");
        MissionCurrent mc = g.next(MissionCurrent.class, T);
        assertThat(mc.seq()).isEqualTo(1);
        assertThat(mc.missionState()).as("AP_Mission resumed: ACTIVE").isEqualTo(3);
        assertThat(mc.missionMode()).as("not in AUTO").isZero();
    }

    @Test
    void runPreArmChecksReportsTheFailureAfterTheAckAndIsRejectedWhileArmed() throws Exception {
        h.start(1, 20, 20);
        TestGcs g = h.gcs(0);
        g.mark();
        assertThat(g.commandAck(MavCmd.RUN_PREARM_CHECKS)).isEqualTo(MavResult.ACCEPTED);
        g.awaitText("PreArm: ", T);
        Statustext t = firstAfterAck(g, MavCmd.RUN_PREARM_CHECKS, Statustext.class);
        assertThat(t).as("the text comes after the ACK").isNotNull();
        assertThat(t.text()).isEqualTo("PreArm: AHRS: waiting for home");
        g.awaitText("EKF3 IMU0 is using GPS", Duration.ofSeconds(30));
        armWhenReady(g);
        assertThat(g.commandAck(MavCmd.RUN_PREARM_CHECKS)).as("armed").isEqualTo(MavResult.TEMPORARILY_REJECTED);
        assertThat(g.commandAck(MavCmd.COMPONENT_ARM_DISARM, 0)).isEqualTo(MavResult.ACCEPTED);
        long before = g.all(Statustext.class).stream().filter(s -> s.text().startsWith("PreArm")).count();
        assertThat(g.commandAck(MavCmd.RUN_PREARM_CHECKS)).as("ready, disarmed").isEqualTo(MavResult.ACCEPTED);
        g.mark();
        g.next(Heartbeat.class, T);
        g.next(Heartbeat.class, T);
        assertThat(g.all(Statustext.class).stream().filter(s -> s.text().startsWith("PreArm")).count())
                .as("checks that pass report nothing").isEqualTo(before);
    }

    @Test
    void missionStartWithAFirstOrLastItemIsDenied() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        upload(g, mission());
        assertThat(g.commandAck(MavCmd.MISSION_START, 2, 0)).isEqualTo(MavResult.DENIED);
        assertThat(g.commandAck(MavCmd.MISSION_START, 0, 4)).isEqualTo(MavResult.DENIED);
        g.mark();
        assertThat(g.awaitHeartbeat(x -> true, T).customMode()).as("still STABILIZE")
                .isEqualTo(CopterMode.STABILIZE.number());
    }

    @Test
    void conditionYawIsTakenInAnyModeAndTurnsAtItsRateUntilTheNextGuidedTarget() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        assertThat(g.commandAck(MavCmd.CONDITION_YAW, 90, 0, 1, 0)).as("STABILIZE takes it")
                .isEqualTo(MavResult.ACCEPTED);
        assertThat(g.commandAck(MavCmd.CONDITION_YAW, 400, 0, 1, 0)).isEqualTo(MavResult.FAILED);
        assertThat(g.commandAck(MavCmd.CONDITION_YAW, 90, 0, 1, 2)).isEqualTo(MavResult.FAILED);
        takeoff(g, 10);
        g.mark();
        assertThat(g.commandAck(MavCmd.CONDITION_YAW, 90, 0, 1, 0)).isEqualTo(MavResult.ACCEPTED);
        GlobalPositionInt start90 = g.next(GlobalPositionInt.class, T);
        GlobalPositionInt at90 = g.awaitPosition(p -> Math.abs(p.hdg() - 9000) < 100, T);
        assertThat(at90.timeBootMs() - start90.timeBootMs()).as("90 deg at ATC_SLEW_YAW (60 deg/s)")
                .isBetween(1300L, 2200L);
        // relative, counter-clockwise, 30 deg/s: 90 deg in 3 s, back to north
        assertThat(g.commandAck(MavCmd.CONDITION_YAW, 90, 30, -1, 1)).isEqualTo(MavResult.ACCEPTED);
        GlobalPositionInt start = g.next(GlobalPositionInt.class, T);
        GlobalPositionInt midway = g.awaitPosition(p -> p.timeBootMs() >= start.timeBootMs() + 1500, T);
        assertThat(midway.hdg()).as("half way after 1.5 s").isBetween(4000, 5000);
        GlobalPositionInt north = g.awaitPosition(p -> p.hdg() < 100 || p.hdg() > 35900, T);
        assertThat(north.timeBootMs() - start.timeBootMs()).isBetween(2800L, 3700L);
        // a full turn is a turn, not nothing
        assertThat(g.commandAck(MavCmd.CONDITION_YAW, 360, 0, 1, 1)).isEqualTo(MavResult.ACCEPTED);
        g.awaitPosition(p -> Math.abs(p.hdg() - 18000) < 500, T);
        g.awaitPosition(p -> p.hdg() < 100 || p.hdg() > 35900, T);
        // a fixed heading lasts until the next GUIDED target without a yaw (set_mode_to_default)
        assertThat(g.commandAck(MavCmd.CONDITION_YAW, 270, 0, 0, 0)).isEqualTo(MavResult.ACCEPTED);
        g.awaitPosition(p -> Math.abs(p.hdg() - 27000) < 100, T);
        assertThat(g.commandAck(MavCmd.DO_REPOSITION, -1, 0, 0, Float.NaN, (float) (latE7(60) / 1e7),
                (float) FleetHarness.LON, 10)).isEqualTo(MavResult.ACCEPTED);
        g.awaitPosition(p -> p.hdg() < 300 || p.hdg() > 35700, T);
    }

    @Test
    void altHoldTakeoffNeedsPilotNavigationAndClimbsAtThePilotsRate() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        streams(g, 10);
        setParam(g, "RC_OVERRIDE_TIME", -1);
        assertThat(g.commandAck(MavCmd.SET_MESSAGE_INTERVAL, ExtendedSysState.ID, 100_000)).isEqualTo(MavResult.ACCEPTED);
        setMode(g, CopterMode.ALT_HOLD);
        armWhenReady(g);
        throttle(g, 1500);
        g.next(Heartbeat.class, T);
        assertThat(g.commandAck(MavCmd.NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 5)).as("param3 0: must navigate")
                .isEqualTo(MavResult.FAILED);
        g.mark();
        assertThat(g.commandAck(MavCmd.NAV_TAKEOFF, 0, 0, 1, 0, 0, 0, 5)).isEqualTo(MavResult.ACCEPTED);
        GlobalPositionInt cmd = g.next(GlobalPositionInt.class, T);
        g.next(ExtendedSysState.class, e -> e.landedState() == MavLandedState.TAKEOFF, T);
        GlobalPositionInt two = g.awaitPosition(p -> p.relativeAlt() > 2000, T);
        GlobalPositionInt four = g.awaitPosition(p -> p.relativeAlt() > 4000, T);
        double climbMps = 2.0 / ((four.timeBootMs() - two.timeBootMs()) / 1000.0);
        assertThat(climbMps).as("PILOT_SPEED_UP 2.5 m/s").isBetween(2.0, 2.6);
        assertThat(two.timeBootMs() - cmd.timeBootMs()).as("spool-up on the ground first").isGreaterThan(1500L);
        g.next(ExtendedSysState.class, e -> e.landedState() == MavLandedState.IN_AIR, T);
        GlobalPositionInt later = g.awaitPosition(p -> p.timeBootMs() > four.timeBootMs() + 5000, T);
        assertThat(later.relativeAlt()).as("holds the take-off altitude").isBetween(4700, 5300);
    }

    @Test
    void loiterTakeoffWithTheThrottleStickLowOnlyHops() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        streams(g, 10);
        assertThat(g.commandAck(MavCmd.SET_MESSAGE_INTERVAL, ExtendedSysState.ID, 100_000)).isEqualTo(MavResult.ACCEPTED);
        setMode(g, CopterMode.LOITER);
        armWhenReady(g);
        g.mark();
        assertThat(g.commandAck(MavCmd.NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 10)).as("LOITER: any param3")
                .isEqualTo(MavResult.ACCEPTED);
        g.next(ExtendedSysState.class, e -> e.landedState() == MavLandedState.IN_AIR, T);
        g.next(ExtendedSysState.class, e -> e.landedState() == MavLandedState.ON_GROUND, T);
        assertThat(g.all(GlobalPositionInt.class).stream().mapToInt(GlobalPositionInt::relativeAlt).max().orElse(0))
                .as("the low stick stops the climb as soon as it lifts off").isLessThan(500);
    }

    @Test
    void loiterTakeoffWithTheThrottleStickAtMidClimbsAndHolds() throws Exception {
        h.start(1, 20);
        TestGcs g = h.gcs(0);
        streams(g, 10);
        setParam(g, "RC_OVERRIDE_TIME", -1);
        setMode(g, CopterMode.LOITER);
        armWhenReady(g);
        throttle(g, 1500);
        g.next(Heartbeat.class, T);
        assertThat(g.commandAck(MavCmd.NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 8)).isEqualTo(MavResult.ACCEPTED);
        GlobalPositionInt up = g.awaitPosition(p -> p.relativeAlt() > 7800, T);
        GlobalPositionInt later = g.awaitPosition(p -> p.timeBootMs() > up.timeBootMs() + 5000, T);
        assertThat(later.relativeAlt()).isBetween(7600, 8400);
        assertThat(Math.hypot(FleetHarness.northOf(later), FleetHarness.eastOf(later))).as("straight up")
                .isLessThan(0.5);
    }
}
