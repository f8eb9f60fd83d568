package org.ardusim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;

/** The sweep's progress line and its estimate, as pure functions. */
class BatchProgressTest {

    @Test
    void theRunInProgressIsNumberedFromOneAndTheEstimateWaitsForAFirstRunDone() {
        assertThat(BatchProgress.of(0, 64, List.of(12.0), 0, 0, 1).line()).isEqualTo("run 1/64 · 1 running · 0 failed");
    }

    @Test
    void theEstimateIsTheMeanRunForEveryRunLeftLessWhatTheCurrentOneHasRun() {
        // 16 done in 960 s (60 s each), run 17 in progress for 20 s: 40 s + 47 runs · 60 s = 2860 s
        BatchProgress p = BatchProgress.of(16, 64, List.of(20.0), 2, 960, 1);
        assertThat(p.etaS()).isEqualTo(40 + 47 * 60.0);
        assertThat(p.line()).isEqualTo("run 17/64 · 1 running · 2 failed · eta 48 min");
        assertThat(BatchProgress.of(16, 64, List.of(75.0), 2, 960, 1).etaS())
                .as("a run longer than the mean: 0 left for it").isEqualTo(47 * 60.0);
        assertThat(BatchProgress.of(1, 8, List.of(3.0), 0, 8, 1).line())
                .isEqualTo("run 2/8 · 1 running · 0 failed · eta 53 s");
    }

    @Test
    void withSeveralJobsTheWorkLeftIsSharedAndTheRunNumberCountsEveryRunStarted() {
        // 14 done in 840 s (60 s each), 3 running for 10, 30 and 50 s, 47 not started, 3 jobs:
        // (50 + 30 + 10 + 47 · 60) / 3 = 970 s
        BatchProgress p = BatchProgress.of(14, 64, List.of(10.0, 30.0, 50.0), 2, 840, 3);
        assertThat(p.etaS()).isEqualTo((50 + 30 + 10 + 47 * 60.0) / 3);
        assertThat(p.line()).isEqualTo("run 17/64 · 3 running · 2 failed · eta 16 min");
        assertThat(BatchProgress.of(62, 64, List.of(5.0, 55.0), 0, 62 * 60, 3).etaS())
                .as("the last two: the sweep ends when the longest-left one does, not sooner").isEqualTo(55.0);
    }

    @Test
    void theLastLineSaysHowManyRanAndFailedWithoutAnEstimate() {
        assertThat(BatchProgress.of(8, 8, List.of(), 1, 400, 2).line()).isEqualTo("run 8/8 · 0 running · 1 failed");
    }
}
