package org.ardusim.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.ardusim.mission.Mission;
import org.ardusim.mission.MissionEnd;
import org.ardusim.mission.MissionItem;
import org.ardusim.mission.MissionOptions;
import org.ardusim.mission.MissionPlanner;
import org.ardusim.mission.geo.GeoPoint;
import org.junit.jupiter.api.Test;

/**
 * Waypoints reached and time left, on a made-up square: take-off to 20 m, four 100 m legs (the first from home,
 * 100 m north), LAND. The vehicle list is MissionPlanner's: 0 home, 1 take-off, 2..5 waypoints, 6 LAND.
 */
class MissionProgressTest {
    private static final double LAT = 39.482;
    private static final double LON = -0.346;
    private static final double DLAT = 100 / 111_195.0;   // 100 m north
    private static final double DLON = 100 / (111_195.0 * Math.cos(Math.toRadians(LAT)));   // 100 m east

    private static List<MissionItem> square(MissionEnd end) {
        Mission m = new Mission("square", MissionItem.home(LAT, LON, 0), List.of(MissionItem.takeoff(20),
                MissionItem.waypoint(LAT + DLAT, LON, 20), MissionItem.waypoint(LAT + DLAT, LON + DLON, 20),
                MissionItem.waypoint(LAT, LON + DLON, 20), MissionItem.waypoint(LAT, LON, 20),
                MissionItem.land(LAT, LON)));
        MissionOptions o = MissionOptions.defaults().withEnd(end);
        return MissionPlanner.vehicleItems(m, o);
    }

    private static MissionProgress tenMps(List<MissionItem> items) {
        return new MissionProgress(List.of(items, items), 10, 15);
    }

    @Test
    void onTheGroundTheWholeMissionIsLeft() {
        MissionProgress p = tenMps(square(MissionEnd.UNMODIFIED));
        assertThat(p.total()).isEqualTo(8);
        assertThat(p.reached()).isZero();
        // climb 20 m (8 s + 2.5 s to reach 2.5 m/s at 1 m/s² and stop), four 100 m legs (10 s + 4 s + 2.5 s lost
        // to 2.5 m/s² and 1 m/s³ each), land from 20 m (10 m at 1.5 m/s, 10 m at 0.5 m/s)
        double expected = 10.5 + 4 * 16.5 + (10 / 1.5 + 10 / 0.5);
        assertThat(p.secondsLeft(0, new GeoPoint(LAT, LON, 0), 0, false)).isCloseTo(expected, within(0.5));
    }

    @Test
    void midLegTheRestIsFromWhereTheUavIs() {
        MissionProgress p = tenMps(square(MissionEnd.UNMODIFIED));
        p.observe(0, 3, false);   // take-off and the first two waypoints reached (seq 1..3)
        assertThat(p.reached()).isEqualTo(1 + 1);   // seq 2 and 3 are waypoints
        GeoPoint halfway = new GeoPoint(LAT + DLAT / 2, LON + DLON, 20);   // on the leg to seq 4
        double expected = (5 + 6.5 / 2) + 16.5 + (10 / 1.5 + 10 / 0.5);   // at speed: only the stop is lost
        assertThat(p.secondsLeft(0, halfway, 4, true)).isCloseTo(expected, within(0.5));
    }

    @Test
    void aCompleteMissionCountsEveryWaypointAndNeedsNothingMore() {
        MissionProgress p = tenMps(square(MissionEnd.UNMODIFIED));
        p.observe(1, -1, true);
        assertThat(p.reached()).isEqualTo(4);
        assertThat(p.secondsLeft(1, new GeoPoint(LAT, LON, 0), 1, false)).isZero();
    }

    @Test
    void reachedNeverGoesBackWhenArduCopterResetsItsMissionOnDisarming() {
        MissionProgress p = tenMps(square(MissionEnd.UNMODIFIED));
        p.observe(0, 6, false);
        p.observe(0, 1, false);   // after landing: MISSION_CURRENT seq 1, MISSION_ITEM_REACHED long gone
        assertThat(p.reached()).isEqualTo(4);
        assertThat(p.secondsLeft(0, new GeoPoint(LAT, LON, 0), 1, false)).as("landed").isZero();
    }

    @Test
    void rtlClimbsFliesHomeAndLands() {
        List<MissionItem> rtl = square(MissionEnd.RTL);
        assertThat(rtl.get(rtl.size() - 1).command()).isEqualTo(org.ardusim.mavlink.MavCmd.NAV_RETURN_TO_LAUNCH);
        MissionProgress p = new MissionProgress(List.of(rtl), 10, 30);
        GeoPoint lastWaypoint = new GeoPoint(LAT, LON + DLON, 20);   // heading for the last waypoint, home
        double toHome = 10 + 6.5 / 2;   // at speed
        double rtlS = (4 + 2.5) + 0 + (20 / 1.5 + 10 / 0.5);   // climb to 30 m, at home already, land
        assertThat(p.secondsLeft(0, lastWaypoint, 5, true)).isCloseTo(toHome + rtlS, within(0.5));
    }

    @Test
    void legsTakeTheSlowerOfTheHorizontalTravelAndTheClimbEachFromAStopToAStop() {
        GeoPoint a = new GeoPoint(LAT, LON, 0);
        assertThat(MissionProgress.leg(a, new GeoPoint(LAT, LON, 50), 10, false)).isCloseTo(20 + 2.5, within(1e-9));
        assertThat(MissionProgress.leg(new GeoPoint(LAT, LON, 50), a, 10, false)).isCloseTo(50 / 1.5 + 1.5,
                within(1e-9));
        assertThat(MissionProgress.leg(a, new GeoPoint(LAT + DLAT, LON, 5), 10, false)).isCloseTo(16.5, within(0.05));
        assertThat(MissionProgress.landingS(4)).isCloseTo(8, within(1e-9));
        assertThat(MissionProgress.landingS(25)).isCloseTo(10 + 20, within(1e-9));
    }

    @Test
    void aLegTooShortForTheCruiseSpeedPeaksLower() {
        // 8 m from a stop: v²/2.5 + 2.5·v = 8 gives v = 2.33 m/s; 8/v + v/2.5 + 2.5
        assertThat(MissionProgress.travelS(8, 10, 2.5, 1, false)).isCloseTo(6.865, within(0.001));
        assertThat(MissionProgress.travelS(65, 10, 2.5, 1, false)).as("just long enough for 10 m/s")
                .isCloseTo(6.5 + 6.5, within(1e-9));
        assertThat(MissionProgress.travelS(0, 10, 2.5, 1, false)).isZero();
    }
}
