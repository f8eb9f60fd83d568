package org.ardusim.copter;

import static org.assertj.core.api.Assertions.assertThat;

import org.ardusim.mavlink.MavCmd;
import org.ardusim.mavlink.MavFrame;
import org.ardusim.mission.MissionItem;
import org.junit.jupiter.api.Test;

/** ArduCopter's storage rules, one command at a time, and the verification built on them. */
class ArduCopterMissionRulesTest {
    static final double LAT = 39.4833511;
    static final double LON = -0.346;

    static MissionItem item(int cmd, int frame, double p1, double p2, double p3, double p4, double alt) {
        return new MissionItem(cmd, frame, p1, p2, p3, p4, LAT, LON, alt, true);
    }

    static MissionItem kept(MissionItem sent) {
        return ArduCopterMissionRules.kept(sent).orElseThrow();
    }

    static double[] params(MissionItem it) {
        return new double[] {it.param1(), it.param2(), it.param3(), it.param4()};
    }

    @Test
    void waypointKeepsOnlyTheHoldTimeAsWholeSeconds() {
        MissionItem k = kept(item(MavCmd.NAV_WAYPOINT, MavFrame.GLOBAL_RELATIVE_ALT_INT, 2.7, 2, 0.5, Double.NaN, 10));
        assertThat(params(k)).containsExactly(2, 0, 0, 0);
        assertThat(k.frame()).isEqualTo(MavFrame.GLOBAL_RELATIVE_ALT);
        assertThat(k.latE7()).isEqualTo(394833511);
        assertThat(k.altM()).isEqualTo((double) (1000 * 0.01f));
        assertThat(k.autoContinue()).isTrue();
    }

    @Test
    void aNegativeHoldWrapsAroundTheUnsignedField() {
        assertThat(kept(item(MavCmd.NAV_WAYPOINT, 3, -1, 0, 0, 0, 10)).param1()).isEqualTo(65535);
    }

    @Test
    void splineWaypointTakeoffAndSetHomeKeepParam1() {
        for (int cmd : new int[] {MavCmd.NAV_SPLINE_WAYPOINT, MavCmd.NAV_TAKEOFF, MavCmd.DO_SET_HOME}) {
            assertThat(params(kept(item(cmd, 3, 3, 4, 5, 6, 20)))).as("cmd %d", cmd).containsExactly(3, 0, 0, 0);
        }
    }

    @Test
    void landKeepsParam1AndTheSignOfParam4() {
        assertThat(params(kept(item(MavCmd.NAV_LAND, 3, 0, 0, 0, 0, 0)))).containsExactly(0, 0, 0, 1);
        assertThat(params(kept(item(MavCmd.NAV_LAND, 3, 5, 1, 1, -3, 0)))).containsExactly(5, 0, 0, -1);
        assertThat(params(kept(item(MavCmd.NAV_LAND, 3, 0, 0, 0, Double.NaN, 0)))).containsExactly(0, 0, 0, 1);
    }

    @Test
    void returnToLaunchKeepsNothingAndNoPosition() {
        MissionItem k = kept(new MissionItem(MavCmd.NAV_RETURN_TO_LAUNCH, 3, 1, 2, 3, 4, LAT, LON, 30, false));
        assertThat(params(k)).containsExactly(0, 0, 0, 0);
        assertThat(k.frame()).isEqualTo(MavFrame.GLOBAL);
        assertThat(new double[] {k.latDeg(), k.lonDeg(), k.altM()}).containsExactly(0, 0, 0);
        assertThat(k.autoContinue()).isTrue();
    }

    @Test
    void loiterUnlimitedKeepsTheSignedRadiusOnly() {
        assertThat(params(kept(item(MavCmd.NAV_LOITER_UNLIM, 3, 9, 9, -25.8, 9, 10)))).containsExactly(0, 0, -25, 0);
    }

    @Test
    void loiterTimeKeepsSecondsDirectionAndCrossTrack() {
        assertThat(params(kept(item(MavCmd.NAV_LOITER_TIME, 3, 12.9, 7, 0, 0, 10)))).containsExactly(12, 0, 1, 0);
        assertThat(params(kept(item(MavCmd.NAV_LOITER_TIME, 3, 12, 7, -1, 1, 10)))).containsExactly(12, 0, -1, 1);
    }

    @Test
    void loiterTurnsPacksTurnsAndRadiusInBytes() {
        assertThat(params(kept(item(MavCmd.NAV_LOITER_TURNS, 3, 3, 0, 20, 0, 10)))).containsExactly(3, 0, 20, 0);
        assertThat(params(kept(item(MavCmd.NAV_LOITER_TURNS, 3, 0.5, 0, -30, 1, 10))))
                .containsExactly(0.5, 0, -30, 1);
        assertThat(params(kept(item(MavCmd.NAV_LOITER_TURNS, 3, 300, 0, 1234, 0, 10))))
                .containsExactly(255, 0, 1230, 0);
    }

    @Test
    void delaysYawJumpAndSpeedKeepTheirFieldsWithoutAPosition() {
        MissionItem delay = kept(item(MavCmd.NAV_DELAY, MavFrame.MISSION, 7.5, -1, 30.9, 2, 10));
        assertThat(params(delay)).containsExactly(7.5, -1, 30, 2);
        assertThat(delay.frame()).isEqualTo(MavFrame.GLOBAL);
        assertThat(delay.latDeg()).isZero();
        assertThat(params(kept(item(MavCmd.CONDITION_DELAY, 2, 4.25, 1, 1, 1, 0)))).containsExactly(4.25, 0, 0, 0);
        assertThat(params(kept(item(MavCmd.CONDITION_YAW, 2, 90.5, 20, -1, 1, 0)))).containsExactly(90.5, 20, -1, 1);
        assertThat(params(kept(item(MavCmd.DO_JUMP, 2, 2, -1, 5, 5, 0)))).containsExactly(2, -1, 0, 0);
        MissionItem speed = kept(MissionItem.changeSpeed(7.5));
        assertThat(params(speed)).containsExactly(1, 7.5, -1, 0);
        assertThat(speed.frame()).isEqualTo(MavFrame.GLOBAL);
    }

    @Test
    void setModeIsNotAMissionCommandForArduCopter() {
        assertThat(ArduCopterMissionRules.kept(item(MavCmd.DO_SET_MODE, 2, 1, 4, 0, 0, 0))).isEmpty();
    }

    @Test
    void nanIsRefusedExceptWhereAPMissionAllowsIt() {
        assertThat(ArduCopterMissionRules.kept(item(MavCmd.NAV_TAKEOFF, 3, 0, 0, 0, Double.NaN, 10))).isPresent();
        assertThat(ArduCopterMissionRules.kept(item(MavCmd.NAV_LOITER_TIME, 3, 0, 0, 0, Double.NaN, 10))).isEmpty();
        assertThat(ArduCopterMissionRules.kept(item(MavCmd.NAV_WAYPOINT, 3, Double.NaN, 0, 0, 0, 10))).isEmpty();
    }

    @Test
    void framesComeBackPlainAndUnknownFramesAreRefused() {
        assertThat(kept(item(MavCmd.NAV_WAYPOINT, MavFrame.GLOBAL_INT, 0, 0, 0, 0, 50)).frame())
                .isEqualTo(MavFrame.GLOBAL);
        assertThat(kept(item(MavCmd.NAV_WAYPOINT, MavFrame.MISSION, 0, 0, 0, 0, 50)).frame())
                .isEqualTo(MavFrame.GLOBAL);
        assertThat(kept(item(MavCmd.NAV_WAYPOINT, MavFrame.GLOBAL_TERRAIN_ALT_INT, 0, 0, 0, 0, 50)).frame())
                .isEqualTo(MavFrame.GLOBAL_TERRAIN_ALT);
        assertThat(ArduCopterMissionRules.kept(item(MavCmd.NAV_WAYPOINT, MavFrame.LOCAL_NED, 0, 0, 0, 0, 5)))
                .isEmpty();
    }

    @Test
    void altitudeIsTruncatedToWholeCentimetresInFloatArithmetic() {
        assertThat(kept(item(MavCmd.NAV_WAYPOINT, 3, 0, 0, 0, 0, 10.019)).altM()).isEqualTo((double) (1001 * 0.01f));
        assertThat(kept(item(MavCmd.NAV_WAYPOINT, 3, 0, 0, 0, 0, -2.5)).altM()).isEqualTo((double) (-250 * 0.01f));
        assertThat(ArduCopterMissionRules.kept(item(MavCmd.NAV_WAYPOINT, 3, 0, 0, 0, 0, 90_000))).isEmpty();
    }

    @Test
    void commandsOutsideTheTableAreKeptAsSent() {
        MissionItem roi = item(201, 3, 1, 2, 3, 4, 10);
        assertThat(kept(roi)).isEqualTo(roi);
    }

    // ---- verification ---------------------------------------------------------------------------------

    /** The item of issue #13: SITL holds param2 0 and the same integer position. */
    @Test
    void theIssueWaypointVerifiesAgainstWhatArduCopterHolds() {
        MissionItem sent = MissionItem.waypoint(LAT, LON, 10).withParams(0, 2, 0, 0);
        MissionItem held = new MissionItem(16, 3, 0, 0, 0, 0, 394833511 / 1e7, -3460000 / 1e7, 1000 * 0.01f, true);
        assertThat(ArduCopterMissionRules.difference(sent, held, false)).isNull();
    }

    @Test
    void aVehicleThatKeepsEverythingAsSentAlsoVerifies() {
        MissionItem sent = MissionItem.waypoint(LAT, LON, 10.015).withParams(1.5, 2, 0, 0);
        MissionItem held = new MissionItem(16, 3, 1.5f, 2f, 0, 0, sent.latE7() / 1e7, sent.lonE7() / 1e7,
                (float) 10.015, true);
        assertThat(ArduCopterMissionRules.difference(sent, held, false)).isNull();
    }

    @Test
    void aFieldNeitherAsSentNorAsKeptIsNamed() {
        MissionItem sent = MissionItem.waypoint(LAT, LON, 10).withParams(3, 2, 0, 0);
        MissionItem held = new MissionItem(16, 3, 0, 0, 0, 0, LAT, LON, 10, true);
        ArduCopterMissionRules.Difference d = ArduCopterMissionRules.difference(sent, held, false);
        assertThat(d.field()).isEqualTo("param1");
        assertThat(d).hasToString("param1 sent 3, vehicle holds 0");
    }

    @Test
    void aPositionOffByOneUnitOfTheIntegerWireDiffers() {
        MissionItem sent = MissionItem.waypoint(LAT, LON, 10);
        MissionItem held = new MissionItem(16, 3, 0, 0, 0, 0, (sent.latE7() + 1) / 1e7, LON, 10, true);
        assertThat(ArduCopterMissionRules.difference(sent, held, false))
                .hasToString("latitude sent 39.4833511, vehicle holds 39.4833512");
        assertThat(ArduCopterMissionRules.difference(sent, held, true)).as("float32 positions").isNull();
    }

    @Test
    void theAltitudeArduCopterTruncatesIsNotADifferenceButAnotherAltitudeIs() {
        MissionItem sent = MissionItem.waypoint(LAT, LON, 10.019);
        MissionItem held = new MissionItem(16, 3, 0, 0, 0, 0, LAT, LON, 1001 * 0.01f, true);
        assertThat(ArduCopterMissionRules.difference(sent, held, false)).isNull();
        MissionItem low = new MissionItem(16, 3, 0, 0, 0, 0, LAT, LON, 9 * 1f, true);
        assertThat(ArduCopterMissionRules.difference(sent, low, false).toString())
                .isEqualTo("altitude sent 10.019 (ArduCopter keeps 10.01), vehicle holds 9");
    }

    @Test
    void anotherCommandOrFrameDiffers() {
        MissionItem sent = MissionItem.takeoff(10);
        assertThat(ArduCopterMissionRules.difference(sent, MissionItem.waypoint(0, 0, 10), false).field())
                .isEqualTo("command");
        MissionItem absolute = new MissionItem(22, MavFrame.GLOBAL, 0, 0, 0, 0, 0, 0, 10, true);
        assertThat(ArduCopterMissionRules.difference(sent, absolute, false))
                .hasToString("frame sent 3, vehicle holds 0");
    }

    @Test
    void aChangeSpeedComesBackInFrameGlobalWithoutPosition() {
        MissionItem sent = MissionItem.changeSpeed(5);
        MissionItem held = new MissionItem(178, MavFrame.GLOBAL, 1, 5, -1, 0, 0, 0, 0, true);
        assertThat(ArduCopterMissionRules.difference(sent, held, false)).isNull();
    }
}
