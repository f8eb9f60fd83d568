package org.ardusim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** The sweep's progress line and its estimate, as pure functions. */
class BatchProgressTest {

    @Test
    void theRunInProgressIsNumberedFromOneAndTheEstimateWaitsForAFirstRunDone() {
        assertThat(BatchProgress.of(0, 64, true, 0, 0, 12).line()).isEqualTo("run 1/64 · 1 running · 0 failed");
    }

    @Test
    void theEstimateIsTheMeanRunForEveryRunLeftLessWhatTheCurrentOneHasRun() {
        // 16 done in 960 s (60 s each), run 17 in progress for 20 s: 40 s + 47 runs · 60 s = 2860 s
        BatchProgress p = BatchProgress.of(16, 64, true, 2, 960, 20);
        assertThat(p.etaS()).isEqualTo(40 + 47 * 60.0);
        assertThat(p.line()).isEqualTo("run 17/64 · 1 running · 2 failed · eta 48 min");
        assertThat(BatchProgress.of(16, 64, true, 2, 960, 75).etaS()).as("a run longer than the mean: 0 left for it")
                .isEqualTo(47 * 60.0);
        assertThat(BatchProgress.of(1, 8, true, 0, 8, 3).line())
                .isEqualTo("run 2/8 · 1 running · 0 failed · eta 53 s");
    }

    @Test
    void theLastLineSaysHowManyRanAndFailedWithoutAnEstimate() {
        assertThat(BatchProgress.of(8, 8, false, 1, 400, 0).line()).isEqualTo("run 8/8 · 0 running · 1 failed");
    }
}
