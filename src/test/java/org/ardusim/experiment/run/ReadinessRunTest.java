package org.ardusim.experiment.run;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CopyOnWriteArrayList;
import org.ardusim.experiment.ExperimentException;
import org.ardusim.experiment.ExperimentListener;
import org.ardusim.experiment.ExperimentRunner;
import org.ardusim.experiment.ReadinessProgress;
import org.ardusim.experiment.config.ExperimentConfig;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/** The runner waits until every UAV says it is ready to arm, and says which are not when it gives up. */
class ReadinessRunTest {
    @TempDir
    Path dir;

    @Test
    @Timeout(60)
    void aTimeoutNamesEveryUavNotReadyAndWhyAndWritesNoResults() throws Exception {
        // embedded vehicles get their GPS fix after 2 s of their own time: at speed-up 1, after a 0.4 s timeout; as
        // ArduPilot, they send no position (GLOBAL_POSITION_INT at 0, 0) before their EKF has an origin
        ExperimentConfig c = ExperimentConfig.defaults().withAll(Map.of("missions.path", "missions/ten",
                "uavs.count", "3", "uavs.readyTimeoutS", "0.4", "output.folder", dir.resolve("out").toString()));
        List<ReadinessProgress> heard = new CopyOnWriteArrayList<>();
        ExperimentRunner runner = listening(new ExperimentRunner(c).basePort(0), heard);
        assertThatThrownBy(runner::run).isInstanceOf(ExperimentException.class)
                .hasMessageStartingWith("3 of 3 UAVs not ready to arm within 0.4 s (uavs.readyTimeoutS): UAV 0: no position yet, GPS fix")
                .hasMessageContaining("UAV 1: no position yet, GPS fix")
                .hasMessageContaining("UAV 2: no position yet, GPS fix")
                .hasMessageContaining("EKF not using GPS");
        assertThat(heard).isNotEmpty();
        assertThat(heard.get(0).statusLine()).startsWith("waiting for UAVs ready to arm: 0/3, ");
        assertThat(Files.exists(dir.resolve("out"))).as("no results folder").isFalse();
    }

    @Test
    @Timeout(60)
    void theWaitEndsWhenEveryUavIsReadyAndSaysSoOnce() throws Exception {
        ExperimentConfig c = ExperimentConfig.defaults().withAll(Map.of("missions.path", "missions/ten",
                "uavs.count", "2", "simulation.speedup", "10", "simulation.timeLimitS", "1",
                "output.folder", dir.toString()));
        List<ReadinessProgress> heard = new CopyOnWriteArrayList<>();
        ExperimentRunner runner = listening(new ExperimentRunner(c).basePort(0), heard);
        var r = runner.run();
        ReadinessProgress last = heard.get(heard.size() - 1);
        assertThat(last.ready()).isEqualTo(2);
        assertThat(last.notReady()).isEmpty();
        assertThat(heard.stream().filter(p -> p.ready() == p.total())).hasSize(1);
        assertThat(Files.readString(r.folder().orElseThrow().resolve("run.log")))
                .contains("every UAV ready to arm after");
    }

    private static ExperimentRunner listening(ExperimentRunner runner, List<ReadinessProgress> heard) {
        runner.machine().addListener(new ExperimentListener() {
            @Override
            public void readiness(ReadinessProgress p) {
                heard.add(p);
            }
        });
        return runner;
    }
}
