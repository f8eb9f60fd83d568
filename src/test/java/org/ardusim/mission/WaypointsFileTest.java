package org.ardusim.mission;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Path;
import java.util.List;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mavlink.MavFrame;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class WaypointsFileTest {
    private static final String HOME = "0\t1\t0\t16\t0\t0\t0\t0\t39.482\t-0.346\t10\t1\n";
    private static final String TAKEOFF = "1\t0\t3\t22\t0\t0\t0\t0\t0\t0\t20\t1\n";

    @Test
    void readsHomeTakeoffWaypointsAndTheFinalLand() throws Exception {
        Mission m = WaypointsFile.read(TestFiles.MISSIONS.resolve("single-square.waypoints"));
        assertThat(m.name()).isEqualTo("single-square");
        assertThat(m.home().command()).isEqualTo(MavCmd.NAV_WAYPOINT);
        assertThat(m.home().latDeg()).isEqualTo(39.482);
        assertThat(m.home().lonDeg()).isEqualTo(-0.346);
        assertThat(m.items()).extracting(MissionItem::command).containsExactly(MavCmd.NAV_TAKEOFF,
                MavCmd.NAV_WAYPOINT, MavCmd.NAV_WAYPOINT, MavCmd.NAV_WAYPOINT, MavCmd.NAV_WAYPOINT, MavCmd.NAV_LAND);
        assertThat(m.takeoff()).get().extracting(MissionItem::altM).isEqualTo(20.0);
        assertThat(m.waypoints()).hasSize(4).allSatisfy(w -> assertThat(w.frame()).isEqualTo(MavFrame.GLOBAL_RELATIVE_ALT));
        assertThat(m.end()).get().extracting(MissionItem::command).isEqualTo(MavCmd.NAV_LAND);
        assertThat(m.horizontalLengthM()).isCloseTo(400, within(0.01));
    }

    @Test
    void writingAndReadingBackGivesAnEqualMission(@TempDir Path dir) throws Exception {
        for (String sample : List.of("single-square", "single-triangle-rtl", "single-spline-circle",
                "single-survey", "loadtest-straight")) {
            Mission original = WaypointsFile.read(TestFiles.MISSIONS.resolve(sample + ".waypoints"));
            Path copy = dir.resolve(sample + ".waypoints");
            WaypointsFile.write(copy, original);
            assertThat(WaypointsFile.read(copy)).as(sample).isEqualTo(original);
        }
    }

    @Test
    void writesTheQgcLayoutWithHomeAsTheCurrentItem() {
        Mission m = new Mission("t", MissionItem.home(39.482, -0.346, 12.5),
                List.of(MissionItem.takeoff(20), MissionItem.waypoint(39.4830001, -0.3461, 20)));
        String text = WaypointsFile.format(m);
        assertThat(text.split("\n")).containsExactly(
                "QGC WPL 110",
                "0\t1\t0\t16\t0\t0\t0\t0\t39.482\t-0.346\t12.5\t1",
                "1\t0\t3\t22\t0\t0\t0\t0\t0\t0\t20\t1",
                "2\t0\t3\t16\t0\t0\t0\t0\t39.4830001\t-0.3461\t20\t1");
    }

    @Test
    void writesAVehicleListFromThePlannerThatReadsBack(@TempDir Path dir) throws Exception {
        Mission m = WaypointsFile.read(TestFiles.MISSIONS.resolve("single-triangle-rtl.waypoints"));
        List<MissionItem> items = MissionPlanner.vehicleItems(m, MissionOptions.defaults().withSpeedMps(7));
        Path file = dir.resolve("planned.waypoints");
        WaypointsFile.write(file, items);
        assertThat(WaypointsFile.read(file).withHome()).isEqualTo(items);
    }

    @Test
    void acceptsSpacesCrlfBlankLinesAByteOrderMarkAndNanParams() throws Exception {
        String text = "\uFEFFQGC WPL 110\r\n0 1 0 16 0 0 0 0 39.482 -0.346 10 1\r\n\r\n"
                + "1 0 3 16 nan 0 0 nan 39.483 -0.346 20 1\r\n";
        Mission m = WaypointsFile.parse("spaces.waypoints", text);
        assertThat(m.waypoints()).hasSize(1);
        assertThat(m.waypoints().get(0).param1()).isNaN();
        assertThat(m.takeoff()).isEmpty();
    }

    @Test
    void refusesAWrongHeaderOnLine1() {
        assertRefused("bad-header.waypoints", 1, "expected the header 'QGC WPL 110', got 'QGC WPL 120'");
    }

    @Test
    void refusesAWrongColumnCountNamingTheColumnsExpected() {
        assertRefused("wrong-column-count.waypoints", 4, "expected 12 tab-separated columns (index, current, frame,"
                + " command, param1-4, latitude, longitude, altitude, autocontinue), got 11");
    }

    @Test
    void refusesANonNumericFieldNamingTheColumn() {
        assertRefused("non-numeric-field.waypoints", 5, "column 9 (latitude): expected a number, got '39.48x'");
    }

    @Test
    void refusesAnUnknownCommandListingTheAcceptedOnes() {
        assertRefused("unknown-command.waypoints", 4, "unknown command 999: expected WAYPOINT 16, SPLINE_WAYPOINT 82,"
                + " TAKEOFF 22, LOITER_TIME 19, DO_CHANGE_SPEED 178, LAND 21 or RETURN_TO_LAUNCH 20");
    }

    @Test
    void refusesAFileWhoseFirstItemIsNotHome() {
        assertRefused("missing-home.waypoints", 2,
                "missing home: expected item 0 (home) as the first item after the header, got item 1");
    }

    @Test
    void refusesAFileWithOnlyTheHeaderAsMissingHome() {
        assertRefusedText("QGC WPL 110\n", 2, "missing home: expected item 0 (home) after the header");
    }

    @Test
    void refusesAHomeAtZeroZero() {
        assertRefusedText("QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t0\t0\t0\t1\n", 2,
                "missing home: item 0 is at 0,0; expected the take-off latitude and longitude");
    }

    @Test
    void refusesAMissionWithoutWaypoints() {
        assertRefused("empty-mission.waypoints", 5,
                "empty mission: expected at least one WAYPOINT or SPLINE_WAYPOINT after home");
    }

    @Test
    void refusesAnEmptyFileOnLine1() {
        assertRefusedText("", 1, "expected the header 'QGC WPL 110', got an empty line");
    }

    @Test
    void refusesAGapInTheIndices() {
        assertRefusedText("QGC WPL 110\n" + HOME + TAKEOFF + "3\t0\t3\t16\t0\t0\t0\t0\t39.483\t-0.346\t20\t1\n", 4,
                "expected item index 2, got 3");
    }

    @Test
    void refusesATakeoffAfterTheFirstItem() {
        assertRefusedText("QGC WPL 110\n" + HOME + "1\t0\t3\t16\t0\t0\t0\t0\t39.483\t-0.346\t20\t1\n"
                + "2\t0\t3\t22\t0\t0\t0\t0\t0\t0\t20\t1\n", 4,
                "TAKEOFF is allowed only as item 1, right after home; found at item 2");
    }

    @Test
    void refusesAnItemAfterTheFinalLand() {
        assertRefusedText("QGC WPL 110\n" + HOME + TAKEOFF + "2\t0\t3\t16\t0\t0\t0\t0\t39.483\t-0.346\t20\t1\n"
                + "3\t0\t3\t21\t0\t0\t0\t0\t0\t0\t0\t1\n" + "4\t0\t3\t16\t0\t0\t0\t0\t39.484\t-0.346\t20\t1\n", 6,
                "nothing may follow the final LAND of line 5: expected the end of the file");
    }

    @Test
    void refusesAnUnsupportedFrame() {
        assertRefusedText("QGC WPL 110\n" + HOME + "1\t0\t10\t16\t0\t0\t0\t0\t39.483\t-0.346\t20\t1\n", 3,
                "unsupported frame 10 for WAYPOINT: expected 0 (GLOBAL), 3 (GLOBAL_RELATIVE_ALT), 5 (GLOBAL_INT)"
                        + " or 6 (GLOBAL_RELATIVE_ALT_INT)");
    }

    @Test
    void refusesALatitudeOutOfRange() {
        assertRefusedText("QGC WPL 110\n" + HOME + "1\t0\t3\t16\t0\t0\t0\t0\t139.483\t-0.346\t20\t1\n", 3,
                "column 9 (latitude): expected -90..90 degrees, got 139.483");
    }

    @Test
    void refusesANonIntegerCommand() {
        assertRefusedText("QGC WPL 110\n" + HOME + "1\t0\t3\t16.5\t0\t0\t0\t0\t39.483\t-0.346\t20\t1\n", 3,
                "column 4 (command): expected an integer, got '16.5'");
    }

    @Test
    void errorMessageIsOneLineWithFileLineAndReason() {
        Path file = TestFiles.resource("unknown-command.waypoints");
        assertThatThrownBy(() -> WaypointsFile.read(file))
                .isInstanceOf(MissionFormatException.class)
                .hasMessageStartingWith(file + ":4: unknown command 999")
                .hasMessageNotContaining("\n");
    }

    @Test
    void aMissingFileIsAnIoErrorNotAFormatError() {
        assertThatThrownBy(() -> WaypointsFile.read(Path.of("no/such/file.waypoints")))
                .isInstanceOf(java.nio.file.NoSuchFileException.class);
    }

    private static void assertRefused(String resource, int line, String detail) {
        Path file = TestFiles.resource(resource);
        assertThatThrownBy(() -> WaypointsFile.read(file))
                .isInstanceOfSatisfying(MissionFormatException.class, e -> {
                    assertThat(e.file()).isEqualTo(file.toString());
                    assertThat(e.line()).isEqualTo(line);
                    assertThat(e.detail()).isEqualTo(detail);
                    assertThat(e.getMessage()).isEqualTo(file + ":" + line + ": " + detail);
                });
    }

    private static void assertRefusedText(String text, int line, String detail) {
        assertThatThrownBy(() -> WaypointsFile.parse("inline.waypoints", text))
                .isInstanceOfSatisfying(MissionFormatException.class, e -> {
                    assertThat(e.line()).isEqualTo(line);
                    assertThat(e.detail()).isEqualTo(detail);
                    assertThat(e.getMessage()).isEqualTo("inline.waypoints:" + line + ": " + detail);
                });
    }
}
