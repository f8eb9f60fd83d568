package org.ardusim.experiment.run;

import static org.assertj.core.api.Assertions.assertThat;

import com.google.gson.JsonObject;
import java.nio.file.Path;
import java.util.List;
import org.ardusim.experiment.ExperimentRunner;
import org.ardusim.experiment.ExperimentState;
import org.ardusim.experiment.RunResult;
import org.ardusim.experiment.config.ExperimentConfig;
import org.ardusim.experiment.output.Outcome;
import org.ardusim.experiment.output.PathSample;
import org.ardusim.mission.Mission;
import org.ardusim.mission.MissionFiles;
import org.ardusim.mission.MissionItem;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/** End to end, headless, embedded vehicles over real TCP: the shipped 10-UAV set flown to its end. */
class TenUavMissionTest {
    @TempDir
    Path out;

    @Test
    @Timeout(180)
    void tenUavsFlyTheShippedSetToTheEndAndEveryResultsFileParses() throws Exception {
        ExperimentConfig config = ExperimentConfig.defaults().withAll(java.util.Map.of(
                "missions.path", "missions/ten",
                "simulation.speedup", "10",
                "output.folder", out.toString()));
        ExperimentRunner runner = new ExperimentRunner(config).basePort(0);
        RunResult r = runner.run();

        assertThat(r.outcome()).as(r.reason()).isEqualTo(Outcome.COMPLETED);
        assertThat(runner.machine().history()).containsExactly(ExperimentState.CONFIGURING,
                ExperimentState.STARTING_UAVS, ExperimentState.UAVS_CONFIGURED, ExperimentState.READY_FOR_TEST,
                ExperimentState.TEST_IN_PROGRESS, ExperimentState.TEST_FINISHED, ExperimentState.SHUTTING_DOWN);
        Path folder = r.folder().orElseThrow();
        List<List<PathSample>> paths = RunChecks.everyFileParses(folder, 10, true);
        JsonObject summary = RunChecks.summary(folder);
        assertThat(summary.get("outcome").getAsString()).isEqualTo("COMPLETED");
        assertThat(summary.getAsJsonObject("collisions").get("count").getAsInt()).isZero();
        assertThat(summary.get("protocolResult").getAsString()).startsWith("10 of 10 UAVs completed");

        List<Mission> missions = MissionFiles.load(Path.of("missions/ten"));
        double radiusM = config.missionOptions().acceptanceRadiusCm() / 100.0;
        for (int i = 0; i < 10; i++) {
            List<PathSample> path = paths.get(i);
            Mission m = missions.get(i);
            PathSample first = path.get(0);
            assertThat(RunChecks.distanceM(first.latDeg(), first.lonDeg(), m.takeoffPoint().latDeg(),
                    m.takeoffPoint().lonDeg())).as("UAV %d starts at its take-off point", i).isLessThan(0.5);
            for (MissionItem wp : m.waypoints()) {
                assertThat(RunChecks.closestApproachM(path, wp.latDeg(), wp.lonDeg()))
                        .as("UAV %d passes %s", i, wp).isLessThanOrEqualTo(radiusM);
            }
            assertThat(path.get(path.size() - 1).zM()).as("UAV %d ends on the ground", i).isLessThan(0.5);
            assertThat(summary.getAsJsonArray("uavs").get(i).getAsJsonObject().get("flightTimeS").getAsDouble())
                    .isGreaterThan(20);
        }
    }
}
