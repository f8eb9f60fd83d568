package org.ardusim.protocol.loadtest;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.data.Offset.offset;

import com.google.gson.JsonParser;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class LoadTestUnitTest {
    @TempDir
    Path dir;

    @Test
    void marksAreInterpolatedBetweenSamplesFromTheUavsOwnStart() {
        MarkTracker t = new MarkTracker(new double[] {5, 10, 15}, 1_000_000_000L, 0);
        t.sample(1, 0, 1_000_000_000L);
        t.sample(1, 3, 1_200_000_000L);   // same sample id: ignored
        t.sample(2, 4, 1_400_000_000L);
        t.sample(3, 12, 2_200_000_000L);  // passes 5 and 10 between 4 m at 0.4 s and 12 m at 1.2 s
        assertThat(t.timesS()[0]).isCloseTo(0.5, offset(1e-9));
        assertThat(t.timesS()[1]).isCloseTo(1.0, offset(1e-9));
        assertThat(t.timesS()[2]).isNaN();
        assertThat(t.passedAll()).isFalse();
        t.sample(4, 16, 2_600_000_000L);
        assertThat(t.timesS()[2]).isCloseTo(1.5, offset(1e-9));
        assertThat(t.passedAll()).isTrue();
    }

    @Test
    void lagStatisticsAgainstTheReference() {
        double[] marks = {5, 10};
        double[][] times = {{1.0, 2.0}, {1.5, 3.0}, {Double.NaN, Double.NaN}};
        LagStats s = LagStats.of(marks, times, new double[] {1.0, 2.0});
        assertThat(s.lags()).hasSize(4);
        assertThat(s.meanS()).isCloseTo(0.375, offset(1e-9));
        assertThat(s.medianS()).isCloseTo(0.25, offset(1e-9));
        assertThat(s.maxS()).isCloseTo(1.0, offset(1e-9));
        assertThat(s.perUavMeanS()[1]).isCloseTo(0.75, offset(1e-9));
        assertThat(s.perUavMeanS()[2]).isNaN();
        assertThat(s.text()).contains("mean 0.375 s").contains("median 0.250 s").contains("max 1.000 s");
    }

    @Test
    void referenceFileRoundTripsAndNamesTheBadLine() throws Exception {
        Path f = dir.resolve("reference.csv");
        ReferenceFile.write(f, new double[] {5, 10}, new double[] {0.9, 1.4});
        assertThat(ReferenceFile.read(f, new double[] {5, 10, 15})).containsExactly(0.9, 1.4, Double.NaN);
        java.nio.file.Files.writeString(f, "mark_m,time_s\n5,abc\n");
        assertThatThrownBy(() -> ReferenceFile.read(f, new double[] {5})).hasMessageContaining("line 2");
    }

    @Test
    void badOptionsAreRefusedWithTheirName() {
        LoadTestProtocol p = new LoadTestProtocol();
        assertThatThrownBy(() -> p.configure(JsonParser.parseString("{\"packetsPerS\": -1}").getAsJsonObject()))
                .hasMessage("packetsPerS must be 0..1000, got -1");
        assertThatThrownBy(() -> p.configure(JsonParser.parseString("{\"bogus\": 1}").getAsJsonObject()))
                .hasMessageContaining("unknown option bogus");
        assertThatThrownBy(() -> p.configure(JsonParser.parseString("{\"reference\": \"/no/such.csv\"}")
                .getAsJsonObject())).hasMessageContaining("reference must be");
        assertThatThrownBy(() -> p.configure(JsonParser.parseString("{\"packetBytes\": 5000}").getAsJsonObject()))
                .hasMessageContaining("packetBytes must be 1..1472");
    }
}
