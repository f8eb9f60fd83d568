package org.ardusim.mission;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class MissionTest {

    @Test
    void itemToStringShowsCommandFrameParamsAndPosition() {
        assertThat(MissionItem.waypoint(39.482, -0.346, 20).withParams(3, 2, 0, 0))
                .hasToString("WAYPOINT(16) frame=3 p=[3, 2, 0, 0] 39.4820000,-0.3460000 20 m");
        assertThat(MissionItem.changeSpeed(7.5)).hasToString("DO_CHANGE_SPEED(178) frame=2 p=[1, 7.5, -1, 0] 0.0000000,0.0000000 0 m");
    }

    @Test
    void missionToStringNamesItAndListsItsFirstItems() throws Exception {
        Mission m = WaypointsFile.read(TestFiles.MISSIONS.resolve("single-square.waypoints"));
        assertThat(m).hasToString("Mission single-square: home 39.4820000,-0.3460000, 6 items [TAKEOFF 20 m,"
                + " WAYPOINT 20 m, WAYPOINT 20 m, WAYPOINT 20 m, WAYPOINT 20 m, LAND 0 m]");
    }

    @Test
    void integerCoordinatesAreDegreesTimesTenToTheSeventhRounded() {
        MissionItem w = MissionItem.waypoint(39.48290069, -0.34716232, 20);
        assertThat(w.latE7()).isEqualTo(394829007);
        assertThat(w.lonE7()).isEqualTo(-3471623);
    }

    @Test
    void aMissionIsImmutable() throws Exception {
        List<MissionItem> items = new ArrayList<>(List.of(MissionItem.waypoint(39.483, -0.346, 20)));
        Mission m = new Mission("m", MissionItem.home(39.482, -0.346, 0), items);
        items.clear();
        assertThat(m.items()).hasSize(1);
        assertThatThrownBy(() -> m.items().clear()).isInstanceOf(UnsupportedOperationException.class);
    }

    @Test
    void thePathStartsAtTheTakeoffPointOnTheGround() throws Exception {
        Mission m = WaypointsFile.read(TestFiles.MISSIONS.resolve("single-square.waypoints"));
        assertThat(m.path()).hasSize(6);
        assertThat(m.path().get(0)).isEqualTo(m.takeoffPoint().withAltM(0));
    }
}
