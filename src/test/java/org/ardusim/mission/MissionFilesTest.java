package org.ardusim.mission;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class MissionFilesTest {

    @Test
    void aFolderMeansItsWaypointsFilesInNameOrder() throws Exception {
        List<Mission> missions = MissionFiles.load(TestFiles.MISSIONS.resolve("ten"));
        assertThat(missions).hasSize(10);
        assertThat(missions.get(0).name()).isEqualTo("uav-01");
        assertThat(missions.get(9).name()).isEqualTo("uav-10");
    }

    @Test
    void aFolderWithOnlyAKmlMeansItsLineStrings(@TempDir Path dir) throws Exception {
        Files.copy(TestFiles.MISSIONS.resolve("three-uavs.kml"), dir.resolve("plan.kml"));
        assertThat(MissionFiles.load(dir)).extracting(Mission::name)
                .containsExactly("north-loop", "west-box", "south-leg");
    }

    @Test
    void anEmptyFolderIsRefusedSayingWhatWasExpected(@TempDir Path dir) {
        assertThatThrownBy(() -> MissionFiles.load(dir)).isInstanceOfSatisfying(MissionFormatException.class, e -> {
            assertThat(e.line()).isZero();
            assertThat(e.getMessage()).isEqualTo(dir + ": no mission in the folder: expected .waypoints files"
                    + " (one per UAV) or one .kml file");
        });
    }

    @Test
    void aFolderWithTwoKmlFilesIsAmbiguous(@TempDir Path dir) throws Exception {
        Files.copy(TestFiles.MISSIONS.resolve("three-uavs.kml"), dir.resolve("a.kml"));
        Files.copy(TestFiles.MISSIONS.resolve("three-uavs.kml"), dir.resolve("b.kml"));
        assertThatThrownBy(() -> MissionFiles.load(dir))
                .hasMessage(dir + ": expected one .kml file in the folder, found 2: [a.kml, b.kml]");
    }

    @Test
    void anUnknownExtensionIsRefused(@TempDir Path dir) throws Exception {
        Path plan = Files.writeString(dir.resolve("mission.plan"), "{}");
        assertThatThrownBy(() -> MissionFiles.load(plan))
                .hasMessage(plan + ": unknown mission file type: expected a .waypoints (QGC WPL 110) or .kml file");
    }

    @Test
    void aMissingPathIsNoSuchFile() {
        assertThatThrownBy(() -> MissionFiles.load(Path.of("missions/none")))
                .isInstanceOf(NoSuchFileException.class).hasMessageContaining("missions/none");
    }

    @Test
    void aMalformedFileInAFolderIsReportedWithItsName(@TempDir Path dir) throws Exception {
        Files.copy(TestFiles.MISSIONS.resolve("ten/uav-01.waypoints"), dir.resolve("a.waypoints"));
        Files.copy(TestFiles.resource("unknown-command.waypoints"), dir.resolve("b.waypoints"));
        assertThatThrownBy(() -> MissionFiles.load(dir)).isInstanceOfSatisfying(MissionFormatException.class,
                e -> assertThat(e.getMessage()).startsWith(dir.resolve("b.waypoints") + ":4: unknown command 999"));
    }
}
