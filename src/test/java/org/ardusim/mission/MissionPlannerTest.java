package org.ardusim.mission;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mavlink.MavFrame;
import org.junit.jupiter.api.Test;

class MissionPlannerTest {
    private static Mission square() throws Exception {
        return WaypointsFile.read(TestFiles.MISSIONS.resolve("single-square.waypoints"));
    }

    @Test
    void defaultsGiveHomeTakeoffWaypointsWithAcceptanceRadiusAndTheFilesLand() throws Exception {
        List<MissionItem> items = MissionPlanner.vehicleItems(square(), MissionOptions.defaults());
        assertThat(items).extracting(MissionItem::command).containsExactly(MavCmd.NAV_WAYPOINT, MavCmd.NAV_TAKEOFF,
                MavCmd.NAV_WAYPOINT, MavCmd.NAV_WAYPOINT, MavCmd.NAV_WAYPOINT, MavCmd.NAV_WAYPOINT, MavCmd.NAV_LAND);
        assertThat(items.get(0).frame()).isEqualTo(MavFrame.GLOBAL);
        assertThat(items.get(0).latDeg()).isEqualTo(39.482);
        assertThat(items.get(1).altM()).isEqualTo(20.0);
        assertThat(items.subList(2, 6)).allSatisfy(w -> {
            assertThat(w.param1()).as("hold s").isZero();
            assertThat(w.param2()).as("acceptance radius m").isEqualTo(2.0);
            assertThat(w.frame()).isEqualTo(MavFrame.GLOBAL_RELATIVE_ALT);
            assertThat(w.altM()).isEqualTo(20.0);
        });
    }

    @Test
    void speedDelayAndRadiusGoIntoTheItems() throws Exception {
        MissionOptions o = MissionOptions.defaults().withSpeedMps(7.5).withWaypointDelayS(3)
                .withAcceptanceRadiusCm(350);
        List<MissionItem> items = MissionPlanner.vehicleItems(square(), o);
        MissionItem speed = items.get(2);
        assertThat(speed.command()).isEqualTo(MavCmd.DO_CHANGE_SPEED);
        assertThat(speed.param1()).as("ground speed").isEqualTo(1.0);
        assertThat(speed.param2()).as("m/s").isEqualTo(7.5);
        assertThat(speed.param3()).as("throttle unchanged").isEqualTo(-1.0);
        assertThat(items.subList(3, 7)).allSatisfy(w -> {
            assertThat(w.param1()).isEqualTo(3.0);
            assertThat(w.param2()).isEqualTo(3.5);
        });
    }

    @Test
    void aSetSpeedReplacesTheFilesOwnSpeedChanges() throws Exception {
        Mission survey = WaypointsFile.read(TestFiles.MISSIONS.resolve("single-survey.waypoints"));
        List<MissionItem> items = MissionPlanner.vehicleItems(survey, MissionOptions.defaults().withSpeedMps(3));
        assertThat(items).filteredOn(i -> i.command() == MavCmd.DO_CHANGE_SPEED).singleElement()
                .extracting(MissionItem::param2).isEqualTo(3.0);
        List<MissionItem> unchanged = MissionPlanner.vehicleItems(survey, MissionOptions.defaults());
        assertThat(unchanged).filteredOn(i -> i.command() == MavCmd.DO_CHANGE_SPEED).singleElement()
                .extracting(MissionItem::param2).isEqualTo(4.0);
    }

    @Test
    void landEndReplacesTheFilesEndingWithLandAtTheLastWaypoint() throws Exception {
        Mission triangle = WaypointsFile.read(TestFiles.MISSIONS.resolve("single-triangle-rtl.waypoints"));
        List<MissionItem> items = MissionPlanner.vehicleItems(triangle, MissionOptions.defaults().withEnd(MissionEnd.LAND));
        MissionItem last = items.get(items.size() - 1);
        MissionItem lastWaypoint = triangle.waypoints().get(triangle.waypoints().size() - 1);
        assertThat(last.command()).isEqualTo(MavCmd.NAV_LAND);
        assertThat(last.latDeg()).isEqualTo(lastWaypoint.latDeg());
        assertThat(last.lonDeg()).isEqualTo(lastWaypoint.lonDeg());
        assertThat(items).filteredOn(i -> i.command() == MavCmd.NAV_RETURN_TO_LAUNCH).isEmpty();
    }

    @Test
    void rtlEndReplacesTheFilesLandAndAsksForTheRtlAltitude() throws Exception {
        MissionOptions o = MissionOptions.defaults().withEnd(MissionEnd.RTL).withRtlAltitudeM(30);
        List<MissionItem> items = MissionPlanner.vehicleItems(square(), o);
        assertThat(items.get(items.size() - 1).command()).isEqualTo(MavCmd.NAV_RETURN_TO_LAUNCH);
        assertThat(items).filteredOn(i -> i.command() == MavCmd.NAV_LAND).isEmpty();
        assertThat(o.vehicleParameters()).containsEntry("RTL_ALT", 3000.0);
    }

    @Test
    void unmodifiedEndLeavesAMissionWithoutEndingAsItIs() throws Exception {
        Mission circle = WaypointsFile.read(TestFiles.MISSIONS.resolve("single-spline-circle.waypoints"));
        List<MissionItem> items = MissionPlanner.vehicleItems(circle, MissionOptions.defaults());
        assertThat(items.get(items.size() - 1).command()).isEqualTo(MavCmd.NAV_SPLINE_WAYPOINT);
        assertThat(items).hasSize(1 + 1 + circle.waypoints().size());
    }

    @Test
    void lowWaypointsAreRaisedToTheMinimumAltitude() throws Exception {
        Mission low = WaypointsFile.parse("low.waypoints", "QGC WPL 110\n"
                + "0\t1\t0\t16\t0\t0\t0\t0\t39.482\t-0.346\t0\t1\n"
                + "1\t0\t3\t16\t0\t0\t0\t0\t39.483\t-0.346\t2\t1\n"
                + "2\t0\t3\t16\t0\t0\t0\t0\t39.484\t-0.346\t9\t1\n");
        List<MissionItem> items = MissionPlanner.vehicleItems(low, MissionOptions.defaults());
        assertThat(items).extracting(MissionItem::altM).containsExactly(0.0, 5.0, 5.0, 9.0);
        assertThat(items.get(1).command()).as("take-off added to the first waypoint's altitude")
                .isEqualTo(MavCmd.NAV_TAKEOFF);
    }

    @Test
    void theAltitudeOverrideAppliesToTakeoffAndEveryWaypoint() throws Exception {
        List<MissionItem> items = MissionPlanner.vehicleItems(square(), MissionOptions.defaults().withAltitudeOverrideM(3));
        assertThat(items.subList(1, 6)).extracting(MissionItem::altM).containsOnly(3.0);
    }

    @Test
    void absoluteAltitudesBecomeRelativeToHome() throws Exception {
        Mission amsl = WaypointsFile.parse("amsl.waypoints", "QGC WPL 110\n"
                + "0\t1\t0\t16\t0\t0\t0\t0\t39.482\t-0.346\t15\t1\n"
                + "1\t0\t0\t16\t0\t0\t0\t0\t39.483\t-0.346\t40\t1\n");
        List<MissionItem> items = MissionPlanner.vehicleItems(amsl, MissionOptions.defaults());
        assertThat(items.get(2).altM()).isEqualTo(25.0);
        assertThat(items.get(2).frame()).isEqualTo(MavFrame.GLOBAL_RELATIVE_ALT);
        assertThat(items.get(1).altM()).isEqualTo(25.0);
    }

    @Test
    void kmlMissionsGetATakeoffAndTheMinimumAltitudeForMissingAltitudes() throws Exception {
        String kml = "<kml><LineString><coordinates>-0.346,39.482 -0.347,39.483 -0.348,39.483,12"
                + "</coordinates></LineString></kml>";
        Mission m = KmlFile.parse("k.kml", kml.getBytes(java.nio.charset.StandardCharsets.UTF_8)).get(0);
        List<MissionItem> items = MissionPlanner.vehicleItems(m, MissionOptions.defaults().withEnd(MissionEnd.LAND));
        assertThat(items).extracting(MissionItem::command).containsExactly(MavCmd.NAV_WAYPOINT, MavCmd.NAV_TAKEOFF,
                MavCmd.NAV_WAYPOINT, MavCmd.NAV_WAYPOINT, MavCmd.NAV_LAND);
        assertThat(items).extracting(MissionItem::altM).containsExactly(0.0, 5.0, 5.0, 12.0, 0.0);
    }

    @Test
    void aHandMadeMissionWithoutWaypointsIsRefusedByName() {
        Mission none = new Mission("nothing", MissionItem.home(39.482, -0.346, 0), List.of(MissionItem.takeoff(10)));
        org.assertj.core.api.Assertions.assertThatThrownBy(
                () -> MissionPlanner.vehicleItems(none, MissionOptions.defaults()))
                .hasMessage("mission nothing has no WAYPOINT or SPLINE_WAYPOINT");
    }

    @Test
    void loiterTimeKeepsItsSecondsAndGetsTheAltitudeRules() throws Exception {
        Mission survey = WaypointsFile.read(TestFiles.MISSIONS.resolve("single-survey.waypoints"));
        List<MissionItem> items = MissionPlanner.vehicleItems(survey, MissionOptions.defaults().withAltitudeOverrideM(8));
        assertThat(items).filteredOn(i -> i.command() == MavCmd.NAV_LOITER_TIME).singleElement().satisfies(l -> {
            assertThat(l.param1()).isEqualTo(5.0);
            assertThat(l.altM()).isEqualTo(8.0);
        });
    }

    @Test
    void planningIsPureTheSameInputGivesTheSameList() throws Exception {
        MissionOptions o = MissionOptions.defaults().withSpeedMps(5).withEnd(MissionEnd.RTL);
        assertThat(MissionPlanner.vehicleItems(square(), o)).isEqualTo(MissionPlanner.vehicleItems(square(), o));
    }
}
