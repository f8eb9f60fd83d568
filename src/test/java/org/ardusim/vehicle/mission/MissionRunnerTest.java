package org.ardusim.vehicle.mission;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.ardusim.mavlink.MavCmd;
import org.junit.jupiter.api.Test;

class MissionRunnerTest {
    private static MissionItem item(int seq, int cmd, float p1, float p2) {
        return new MissionItem(seq, 3, cmd, 1, p1, p2, 0, 0, 0, 0, 10);
    }

    private static final class Recorder implements MissionRunner.Executor {
        final List<String> log = new ArrayList<>();

        @Override
        public void startNav(MissionItem item) {
            log.add("nav" + item.seq());
        }

        @Override
        public void runDo(MissionItem item) {
            log.add("do" + item.seq());
        }
    }

    @Test
    void aDoCommandBetweenTwoWaypointsRunsWhenTheFirstIsReachedNotWhenItStarts() {
        // ArduPilot (AP_Mission::advance_current_nav_cmd): the DO items after nav item N start when N completes,
        // just before N+1 starts; so a DO_CHANGE_SPEED after waypoint 2 applies from waypoint 2 on
        MissionRunner r = new MissionRunner();
        r.load(List.of(item(0, MavCmd.NAV_WAYPOINT, 0, 0),
                item(1, MavCmd.NAV_WAYPOINT, 0, 0),
                item(2, MavCmd.NAV_WAYPOINT, 0, 0),
                item(3, MavCmd.DO_CHANGE_SPEED, 1, 3),
                item(4, MavCmd.NAV_WAYPOINT, 0, 0)));
        Recorder rec = new Recorder();
        r.startFrom(1, rec);
        r.advance(rec);
        assertThat(rec.log).as("flying toward waypoint 2: the speed change has not run").containsExactly("nav1", "nav2");
        r.advance(rec);
        assertThat(rec.log).as("waypoint 2 reached: the change runs, then waypoint 4 starts")
                .containsExactly("nav1", "nav2", "do3", "nav4");
    }

    @Test
    void doCommandsBeforeTheFirstAndAfterTheLastNavItemRunToo() {
        MissionRunner r = new MissionRunner();
        r.load(List.of(item(0, MavCmd.NAV_WAYPOINT, 0, 0),
                item(1, MavCmd.DO_CHANGE_SPEED, 1, 5),
                item(2, MavCmd.NAV_WAYPOINT, 0, 0),
                item(3, MavCmd.DO_CHANGE_SPEED, 1, 2)));
        Recorder rec = new Recorder();
        assertThat(r.startFrom(1, rec)).isTrue();
        assertThat(r.advance(rec)).as("no navigation item left").isFalse();
        assertThat(rec.log).containsExactly("do1", "nav2", "do3");
    }

    @Test
    void doCommandsStartBeforeTheFollowingNavCommandAndJumpsRepeat() {
        MissionRunner r = new MissionRunner();
        r.load(List.of(item(0, MavCmd.NAV_WAYPOINT, 0, 0),
                item(1, MavCmd.NAV_TAKEOFF, 0, 0),
                item(2, MavCmd.NAV_WAYPOINT, 0, 0),
                item(3, MavCmd.DO_CHANGE_SPEED, 1, 3),
                item(4, MavCmd.NAV_WAYPOINT, 0, 0),
                item(5, MavCmd.DO_JUMP, 2, 1),
                item(6, MavCmd.NAV_RETURN_TO_LAUNCH, 0, 0)));
        Recorder rec = new Recorder();
        assertThat(r.startFrom(1, rec)).isTrue();
        while (r.advance(rec)) {
            // run to the end
        }
        assertThat(rec.log).containsExactly("nav1", "nav2", "do3", "nav4", "nav2", "do3", "nav4", "nav6");
    }

    @Test
    void peekDoesNotConsumeJumpCounters() {
        MissionRunner r = new MissionRunner();
        r.load(List.of(item(0, MavCmd.NAV_WAYPOINT, 0, 0), item(1, MavCmd.NAV_WAYPOINT, 0, 0),
                item(2, MavCmd.DO_JUMP, 1, 1), item(3, MavCmd.NAV_LAND, 0, 0)));
        Recorder rec = new Recorder();
        r.startFrom(1, rec);
        assertThat(r.peekNextNav().seq()).isEqualTo(1);
        assertThat(r.peekNextNav().seq()).isEqualTo(1);
        r.advance(rec);
        assertThat(r.peekNextNav().seq()).isEqualTo(3);
        assertThat(r.setCurrent(9)).isFalse();
    }

    @Test
    void setCurrentOnADoCommandReportsTheNextNavItemAndResumesAtTheDoCommand() {
        MissionRunner r = new MissionRunner();
        r.load(List.of(item(0, MavCmd.NAV_WAYPOINT, 0, 0), item(1, MavCmd.NAV_TAKEOFF, 0, 0),
                item(2, MavCmd.NAV_WAYPOINT, 0, 0), item(3, MavCmd.DO_CHANGE_SPEED, 1, 3),
                item(4, MavCmd.NAV_WAYPOINT, 0, 0), item(5, MavCmd.DO_CHANGE_SPEED, 1, 5)));
        assertThat(r.setCurrent(3)).isTrue();
        assertThat(r.reported()).as("AP_Mission's current navigation item").isEqualTo(4);
        assertThat(r.state()).isEqualTo(MissionRunner.State.STOPPED);
        Recorder rec = new Recorder();
        assertThat(r.startFrom(r.resumeFrom(), rec)).isTrue();
        assertThat(rec.log).as("the DO command chosen runs on resuming").containsExactly("do3", "nav4");
        assertThat(r.setCurrent(5)).as("no navigation item from there").isFalse();
    }
}
