package org.ardusim.mission;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Path;
import java.util.List;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mavlink.MavFrame;
import org.junit.jupiter.api.Test;

class KmlFileTest {

    @Test
    void eachLineStringIsOneMissionNamedAfterItsPlacemark() throws Exception {
        List<Mission> missions = KmlFile.read(TestFiles.MISSIONS.resolve("three-uavs.kml"));
        assertThat(missions).extracting(Mission::name).containsExactly("north-loop", "west-box", "south-leg");
        Mission north = missions.get(0);
        assertThat(north.home().latDeg()).isEqualTo(39.48380135);
        assertThat(north.home().lonDeg()).isEqualTo(-0.34948702);
        assertThat(north.items()).hasSize(3).allSatisfy(i -> {
            assertThat(i.command()).isEqualTo(MavCmd.NAV_WAYPOINT);
            assertThat(i.frame()).isEqualTo(MavFrame.GLOBAL_RELATIVE_ALT);
            assertThat(i.altM()).isEqualTo(15.0);
        });
        assertThat(missions.get(1).waypoints()).hasSize(4);
        assertThat(missions.get(2).waypoints()).hasSize(2);
    }

    @Test
    void toleratesNoNamespaceNestedFoldersMultiGeometryTabsAndMissingAltitudes() throws Exception {
        List<Mission> missions = KmlFile.read(TestFiles.resource("no-namespace-multigeometry.kml"));
        assertThat(missions).extracting(Mission::name)
                .containsExactly("pair-1", "pair-2", "no-namespace-multigeometry-3");
        assertThat(missions.get(0).waypoints().get(0).altM()).isEqualTo(12.0);
        assertThat(missions.get(1).home().lonDeg()).isEqualTo(-0.348);
        assertThat(missions.get(2).waypoints().get(0).altM()).isEqualTo(22.0);
    }

    @Test
    void aCoordinateWithoutAltitudeIsAtZeroAboveHome() throws Exception {
        String kml = "<kml><Placemark><LineString><coordinates>-0.346,39.482 -0.347,39.483</coordinates>"
                + "</LineString></Placemark></kml>";
        Mission m = KmlFile.parse("flat.kml", kml.getBytes(java.nio.charset.StandardCharsets.UTF_8)).get(0);
        assertThat(m.name()).isEqualTo("flat-1");
        assertThat(m.waypoints().get(0).altM()).isZero();
    }

    @Test
    void refusesADocumentWithoutLineStringAtItsEnd() {
        assertRefused("no-linestring.kml", 11, "no LineString found: expected one LineString (a path) per UAV");
    }

    @Test
    void refusesABadCoordinateTupleOnItsOwnLine() {
        assertRefused("bad-coordinate-tuple.kml", 9, "bad coordinate tuple '-0.348;39.484;20': expected lon,lat[,alt]");
    }

    @Test
    void refusesALineStringWithASinglePointAsAnEmptyMission() {
        assertRefused("one-point-linestring.kml", 6, "empty mission: a LineString needs at least 2 coordinates"
                + " (the take-off point and one waypoint), got 1");
    }

    @Test
    void refusesAFileThatIsNotXml() {
        Path file = TestFiles.resource("not-xml.kml");
        assertThatThrownBy(() -> KmlFile.read(file)).isInstanceOfSatisfying(MissionFormatException.class, e -> {
            assertThat(e.line()).isEqualTo(1);
            assertThat(e.detail()).startsWith("expected a well-formed KML (XML) document: ");
        });
    }

    @Test
    void refusesMismatchedElementsOnTheLineWhereTheyClash() {
        Path file = TestFiles.resource("unclosed-element.kml");
        assertThatThrownBy(() -> KmlFile.read(file)).isInstanceOfSatisfying(MissionFormatException.class, e -> {
            assertThat(e.line()).isEqualTo(7);
            assertThat(e.detail()).startsWith("expected a well-formed KML (XML) document: ").contains("Placemark");
        });
    }

    @Test
    void refusesDoctypesSoExternalEntitiesAreNeverRead() {
        Path file = TestFiles.resource("external-entity.kml");
        assertThatThrownBy(() -> KmlFile.read(file)).isInstanceOfSatisfying(MissionFormatException.class, e -> {
            assertThat(e.line()).isEqualTo(2);
            assertThat(e.detail()).isEqualTo(
                    "expected a KML document without DOCTYPE: DTDs and entities are refused for safety");
        });
    }

    @Test
    void refusesALongitudeOutOfRangeHintingAtTheLonLatOrder() {
        String kml = "<kml>\n<LineString><coordinates>\n39.482,-0.346\n200.5,39.483\n</coordinates></LineString></kml>";
        assertThatThrownBy(() -> KmlFile.parse("swapped.kml", kml.getBytes(java.nio.charset.StandardCharsets.UTF_8)))
                .isInstanceOfSatisfying(MissionFormatException.class, e -> {
                    assertThat(e.line()).isEqualTo(4);
                    assertThat(e.getMessage()).isEqualTo("swapped.kml:4: bad coordinate tuple '200.5,39.483':"
                            + " expected longitude in -180..180 and latitude in -90..90 (lon,lat order)");
                });
    }

    @Test
    void writtenMissionsReadBackWithTheirNamesAndPositions(@org.junit.jupiter.api.io.TempDir Path dir)
            throws Exception {
        List<Mission> ten = MissionFiles.load(TestFiles.MISSIONS.resolve("ten"));
        Path file = dir.resolve("missions.kml");
        KmlFile.write(file, ten.stream().map(m -> m.withName(m.name() + " <&>")).toList());
        List<Mission> back = KmlFile.read(file);
        assertThat(back).hasSize(10);
        for (int i = 0; i < ten.size(); i++) {
            assertThat(back.get(i).name()).isEqualTo(ten.get(i).name() + " <&>");
            assertThat(back.get(i).path()).isEqualTo(ten.get(i).path());
        }
    }

    private static void assertRefused(String resource, int line, String detail) {
        Path file = TestFiles.resource(resource);
        assertThatThrownBy(() -> KmlFile.read(file)).isInstanceOfSatisfying(MissionFormatException.class, e -> {
            assertThat(e.file()).isEqualTo(file.toString());
            assertThat(e.line()).isEqualTo(line);
            assertThat(e.detail()).isEqualTo(detail);
        });
    }
}
