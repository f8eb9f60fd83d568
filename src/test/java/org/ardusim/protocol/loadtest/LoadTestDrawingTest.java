package org.ardusim.protocol.loadtest;

import static org.assertj.core.api.Assertions.assertThat;

import com.google.gson.JsonParser;
import java.util.ArrayList;
import java.util.List;
import org.ardusim.mission.MissionOptions;
import org.ardusim.protocol.ExperimentInfo;
import org.ardusim.protocol.MapDrawing;
import org.junit.jupiter.api.Test;

class LoadTestDrawingTest {

    @Test
    void marksCoverThePathButNotItsEndAndTheMapShowsOneOverlappedLine() {
        LoadTestProtocol p = new LoadTestProtocol();
        p.configure(JsonParser.parseString("{\"lengthM\": 100, \"markM\": 10, \"reference\": \"none\"}")
                .getAsJsonObject());
        ExperimentInfo info = new ExperimentInfo(3, 39.482, -0.346, List.of(), MissionOptions.defaults(), 1, 1);
        assertThat(p.startPositions(info)).hasSize(3).allSatisfy(s -> {
            assertThat(s.latDeg()).isEqualTo(39.482);
            assertThat(s.lonDeg()).isEqualTo(-0.346);
        });
        p.initialize(info);
        assertThat(p.marksM()).containsExactly(10, 20, 30, 40, 50, 60, 70, 80, 90);
        assertThat(p.hasSetup()).isFalse();
        assertThat(p.isFinished()).isFalse();
        List<String> drawn = new ArrayList<>();
        p.mapDrawing().orElseThrow().draw(new MapDrawing.MapCanvas() {
            @Override
            public void line(double lat1Deg, double lon1Deg, double lat2Deg, double lon2Deg, int rgb, float w) {
                drawn.add("line " + Math.round((lat2Deg - lat1Deg) * 111_000));
            }

            @Override
            public void circle(double latDeg, double lonDeg, double radiusM, int rgb) {
                drawn.add("circle");
            }

            @Override
            public void text(double latDeg, double lonDeg, String text, int rgb) {
                drawn.add("text");
            }
        });
        assertThat(drawn).containsExactly("line 100");
    }
}
