package org.ardusim.experiment.output;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class PathStoreTest {
    @TempDir
    Path dir;

    private static PathSample sample(Random r, int i) {
        String[] modes = {"GUIDED", "AUTO", "LAND", "", "RTL, then \"LAND\""};
        return new PathSample(i * 0.2 + r.nextDouble() * 1e-9, 39 + r.nextDouble(), -0.3 - r.nextDouble(),
                r.nextGaussian() * 100, r.nextGaussian() * 3000, r.nextGaussian(), r.nextDouble() * 1e-12,
                i % 7 == 0 ? Double.NaN : r.nextDouble() * 20, r.nextDouble() * 360, modes[r.nextInt(modes.length)]);
    }

    @Test
    void pathsComeBackExactlyAsAddedAcrossBlockBoundariesAndUavsInterleaved() throws Exception {
        int[] sizes = {0, 1, PathStore.BLOCK_SAMPLES - 1, PathStore.BLOCK_SAMPLES, 3 * PathStore.BLOCK_SAMPLES + 5};
        List<List<PathSample>> added = new ArrayList<>();
        for (int u = 0; u < sizes.length; u++) {
            added.add(new ArrayList<>());
        }
        Random r = new Random(7);
        try (PathStore store = new PathStore(dir.resolve("p.spool"), sizes.length)) {
            // round-robin as the runner samples: every UAV's blocks interleave in the spool file
            for (int i = 0; i < sizes[sizes.length - 1]; i++) {
                for (int u = 0; u < sizes.length; u++) {
                    if (i < sizes[u]) {
                        PathSample s = sample(r, i);
                        store.add(u, s);
                        added.get(u).add(s);
                    }
                }
            }
            for (int u = 0; u < sizes.length; u++) {
                assertThat(store.size(u)).isEqualTo(sizes[u]);
                assertThat(store.path(u)).as("UAV %d", u).containsExactlyElementsOf(added.get(u));
            }
            long full = 0;
            for (int s : sizes) {
                full += s / PathStore.BLOCK_SAMPLES;
            }
            assertThat(Files.size(store.file())).as("only full blocks on disk")
                    .isEqualTo(full * PathStore.BLOCK_SAMPLES * PathStore.RECORD_BYTES);
            // a path can be read while recording goes on
            store.add(1, sample(r, 99));
            assertThat(store.path(1)).hasSize(2);
        }
    }

    @Test
    void theViewIsAscendingReadsOnDemandAndCloseDeletesTheSpool() throws Exception {
        Path f = dir.resolve("v.spool");
        PathStore store = new PathStore(f, 3);
        Random r = new Random(1);
        for (int i = 0; i < 300; i++) {
            store.add(2, sample(r, i));
            store.add(0, sample(r, i));
        }
        Map<Integer, List<PathSample>> view = store.view();
        assertThat(view.keySet()).containsExactly(0, 1, 2);
        assertThat(view.get(1)).isEmpty();
        assertThat(view.get(3)).isNull();
        assertThat(view.get(2)).hasSize(300);
        store.add(2, sample(r, 300));
        assertThat(view.get(2)).as("a later read sees the new sample: nothing is cached").hasSize(301);
        assertThat(PathStore.ascending(view)).isSameAs(view);
        assertThat(PathStore.ascending(Map.of(1, List.of(), 0, List.of())).keySet()).containsExactly(0, 1);
        store.close();
        assertThat(f).doesNotExist();
        assertThatThrownBy(() -> store.add(0, sample(r, 0))).isInstanceOf(IllegalStateException.class);
    }

    @Test
    void aRunsWriterDeletesItsSpoolWhenTheFolderIsFinished() throws Exception {
        ResultsFolder folder = ResultsFolder.create(dir, "mission",
                java.time.Clock.fixed(java.time.Instant.parse("2026-12-22T10:00:00Z"), java.time.ZoneOffset.UTC));
        ResultsWriter w = new ResultsWriter(folder);
        PathStore store = w.pathStore(1);
        Random r = new Random(2);
        for (int i = 0; i < 200; i++) {
            store.add(0, sample(r, i));
        }
        Path spool = store.file();
        assertThat(spool).exists();
        w.writePaths(store.view(), 1);
        assertThat(PathCsv.read(folder.dir().resolve("path_0.csv"))).hasSize(200);
        Path done = w.finish();
        assertThat(spool).doesNotExist();
        try (var files = Files.list(done)) {
            assertThat(files.map(p -> p.getFileName().toString())).noneMatch(n -> n.contains("spool"));
        }
    }
}
