package org.ardusim.mission;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mission.geo.GeoPoint;
import org.ardusim.mission.geo.LocalFrame;
import org.junit.jupiter.api.Test;

/** Every file shipped in missions/ parses and keeps the promises missions/README.md makes. */
class SampleMissionsTest {
    private static final GeoPoint DEFAULT_HOME = GeoPoint.of(39.482, -0.346);

    @Test
    void everyShippedSampleParses() throws Exception {
        List<Path> files;
        try (Stream<Path> s = Files.walk(TestFiles.MISSIONS)) {
            files = s.filter(p -> p.toString().endsWith(".waypoints") || p.toString().endsWith(".kml")).sorted()
                    .toList();
        }
        assertThat(files).hasSizeGreaterThanOrEqualTo(16);
        for (Path f : files) {
            List<Mission> missions = MissionFiles.load(f);
            assertThat(missions).as(f.toString()).isNotEmpty();
            for (Mission m : missions) {
                assertThat(m.waypoints()).as(f.toString()).isNotEmpty();
                assertThat(m.takeoffPoint().horizontalDistanceM(DEFAULT_HOME)).as("%s near home", f)
                        .isLessThan(1000);
                for (MissionItem w : m.waypoints()) {
                    assertThat(w.altM()).as("%s altitude", f).isBetween(5.0, 30.0);
                }
            }
        }
    }

    @Test
    void theTenUavSetHasTenDistinctTakeoffPointsAtLeast10MetresApart() throws Exception {
        List<Mission> ten = MissionFiles.load(TestFiles.MISSIONS.resolve("ten"));
        assertThat(ten).extracting(Mission::name).containsExactly("uav-01", "uav-02", "uav-03", "uav-04", "uav-05",
                "uav-06", "uav-07", "uav-08", "uav-09", "uav-10");
        for (int i = 0; i < ten.size(); i++) {
            for (int j = i + 1; j < ten.size(); j++) {
                assertThat(ten.get(i).takeoffPoint().horizontalDistanceM(ten.get(j).takeoffPoint()))
                        .as("uav %d to %d", i + 1, j + 1).isGreaterThanOrEqualTo(10);
            }
        }
    }

    @Test
    void theTenUavRoutesNeverCrossAndKeepTenMetresApart() throws Exception {
        List<Mission> ten = MissionFiles.load(TestFiles.MISSIONS.resolve("ten"));
        LocalFrame frame = new LocalFrame(DEFAULT_HOME);
        for (int i = 0; i < ten.size(); i++) {
            for (int j = i + 1; j < ten.size(); j++) {
                double d = minDistanceM(frame, ten.get(i).path(), ten.get(j).path());
                assertThat(d).as("routes of uav %d and %d", i + 1, j + 1).isGreaterThanOrEqualTo(10);
            }
        }
    }

    @Test
    void theTenUavMissionsTakeAtMostAFewMinutesAt5Mps() throws Exception {
        for (Mission m : MissionFiles.load(TestFiles.MISSIONS.resolve("ten"))) {
            assertThat(m.horizontalLengthM() / 5).as(m.name()).isLessThan(120);
            assertThat(m.end()).get().extracting(MissionItem::command).isEqualTo(MavCmd.NAV_LAND);
        }
    }

    @Test
    void theLoadTestPathIsStraight3KmAt5MetresSo5MinutesAt10Mps() throws Exception {
        Mission m = WaypointsFile.read(TestFiles.MISSIONS.resolve("loadtest-straight.waypoints"));
        assertThat(m.takeoffPoint().horizontalDistanceM(DEFAULT_HOME)).isLessThan(0.01);
        assertThat(m.waypoints()).singleElement().satisfies(w -> assertThat(w.altM()).isEqualTo(5.0));
        assertThat(m.horizontalLengthM()).isCloseTo(3000, within(0.5));
        assertThat(m.horizontalLengthM() / 10).isCloseTo(300, within(0.1));
    }

    @Test
    void theKmlHoldsSeveralUavsWithDistinctTakeoffPoints() throws Exception {
        List<Mission> kml = MissionFiles.load(TestFiles.MISSIONS.resolve("three-uavs.kml"));
        assertThat(kml).hasSize(3);
        assertThat(kml.get(0).takeoffPoint().horizontalDistanceM(kml.get(1).takeoffPoint())).isGreaterThan(10);
        assertThat(kml.get(1).takeoffPoint().horizontalDistanceM(kml.get(2).takeoffPoint())).isGreaterThan(10);
    }

    /** Smallest distance between two polylines in the local frame (segments do not cross when it is > 0). */
    private static double minDistanceM(LocalFrame f, List<GeoPoint> a, List<GeoPoint> b) {
        double min = Double.MAX_VALUE;
        for (int i = 1; i < a.size(); i++) {
            for (int j = 1; j < b.size(); j++) {
                double[] p1 = xy(f, a.get(i - 1));
                double[] p2 = xy(f, a.get(i));
                double[] q1 = xy(f, b.get(j - 1));
                double[] q2 = xy(f, b.get(j));
                min = Math.min(min, Math.min(Math.min(pointSegment(p1, q1, q2), pointSegment(p2, q1, q2)),
                        Math.min(pointSegment(q1, p1, p2), pointSegment(q2, p1, p2))));
            }
        }
        return min;
    }

    private static double[] xy(LocalFrame f, GeoPoint p) {
        var e = f.toEnu(p.withAltM(0));
        return new double[] {e.eastM(), e.northM()};
    }

    private static double pointSegment(double[] p, double[] a, double[] b) {
        double dx = b[0] - a[0];
        double dy = b[1] - a[1];
        double len2 = dx * dx + dy * dy;
        double t = len2 == 0 ? 0 : Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2));
        return Math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
    }
}
