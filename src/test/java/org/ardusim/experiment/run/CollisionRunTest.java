package org.ardusim.experiment.run;

import static org.assertj.core.api.Assertions.assertThat;

import com.google.gson.JsonObject;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Map;
import org.ardusim.experiment.ExperimentListener;
import org.ardusim.experiment.ExperimentRunner;
import org.ardusim.experiment.RunResult;
import org.ardusim.experiment.collision.CollisionEvent;
import org.ardusim.experiment.config.ExperimentConfig;
import org.ardusim.experiment.output.Outcome;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/** A forced collision: two UAVs fly head-on along one line at one altitude; the detector reports it. */
class CollisionRunTest {
    @TempDir
    Path dir;

    private static final double LAT = 39.482;
    private static final double LON = -0.346;
    private static final double DEG_PER_M_LON = 1 / (Math.toRadians(1) * 6_371_008.8 * Math.cos(Math.toRadians(LAT)));

    private static String mission(double fromEastM, double toEastM) {
        double a = LON + fromEastM * DEG_PER_M_LON;
        double b = LON + toEastM * DEG_PER_M_LON;
        return String.format(Locale.ROOT, "QGC WPL 110%n"
                + "0\t1\t0\t16\t0\t0\t0\t0\t%.8f\t%.8f\t0\t1%n"
                + "1\t0\t3\t22\t0\t0\t0\t0\t0\t0\t10\t1%n"
                + "2\t0\t3\t16\t0\t0\t0\t0\t%.8f\t%.8f\t10\t1%n"
                + "3\t0\t3\t21\t0\t0\t0\t0\t%.8f\t%.8f\t0\t1%n", LAT, a, LAT, b, LAT, b);
    }

    @Test
    @Timeout(120)
    void headOnUavsCollideAndTheCollisionIsLoggedReportedAndLandsEveryone() throws Exception {
        Path missions = Files.createDirectories(dir.resolve("crossing"));
        Files.writeString(missions.resolve("a.waypoints"), mission(-50, 50));
        Files.writeString(missions.resolve("b.waypoints"), mission(50, -50));
        ExperimentConfig config = ExperimentConfig.defaults().withAll(Map.of(
                "missions.path", missions.toString(),
                "simulation.speedup", "10",
                "collision.periodS", "0.1",
                "collision.distanceM", "8",
                "collision.landAllOnCollision", "true",
                "simulation.timeLimitS", "120",
                "output.folder", dir.resolve("out").toString()));
        ExperimentRunner runner = new ExperimentRunner(config).basePort(0);
        java.util.List<CollisionEvent> heard = new java.util.concurrent.CopyOnWriteArrayList<>();
        runner.machine().addListener(new ExperimentListener() {
            @Override
            public void collision(CollisionEvent event) {
                heard.add(event);
            }
        });
        RunResult r = runner.run();

        assertThat(r.outcome()).as(r.reason()).isEqualTo(Outcome.COMPLETED);
        assertThat(heard).hasSize(1);
        CollisionEvent e = heard.get(0);
        assertThat(e.uavA()).isZero();
        assertThat(e.uavB()).isEqualTo(1);
        assertThat(Math.abs(e.xM())).as("they meet half-way").isLessThan(15);
        Path folder = r.folder().orElseThrow();
        RunChecks.everyFileParses(folder, 2, true);
        JsonObject summary = RunChecks.summary(folder);
        assertThat(summary.getAsJsonObject("collisions").get("count").getAsInt()).isEqualTo(1);
        assertThat(Files.readString(folder.resolve("run.log"))).contains("COLLISION").contains("land");
        var paths = RunChecks.everyFileParses(folder, 2, true);
        for (var p : paths) {
            assertThat(p.stream().anyMatch(s -> s.mode().equals("LAND"))).as("told to land").isTrue();
            assertThat(p.get(p.size() - 1).zM()).isLessThan(0.5);
        }
    }
}
