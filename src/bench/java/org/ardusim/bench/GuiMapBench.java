package org.ardusim.bench;

import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.util.Arrays;
import java.util.Locale;
import javax.swing.SwingUtilities;
import org.ardusim.experiment.config.RenderingQuality;
import org.ardusim.gui.map.LatestSnapshot;
import org.ardusim.gui.map.MapView;
import org.ardusim.gui.map.TestScenes;
import org.ardusim.gui.map.TileSource;

/**
 * Paint time of the map with many UAVs and long flown paths, per rendering quality level, offscreen (a
 * BufferedImage; runs headless). Prints median and 95th percentile per level and the ratio to RQ1 measured in the
 * same run.
 *
 * <pre>
 * mvn -q -o test-compile &amp;&amp; java -Djava.awt.headless=true -cp target/classes:target/test-classes:$(cat cp.txt) \
 *     org.ardusim.bench.GuiMapBench [uavs] [pointsPerPath] [frames]
 * </pre>
 * (cp.txt from {@code mvn -q dependency:build-classpath -Dmdep.outputFile=cp.txt}).
 */
public final class GuiMapBench {
    private GuiMapBench() {
    }

    public static void main(String[] args) throws Exception {
        int uavs = args.length > 0 ? Integer.parseInt(args[0]) : 500;
        int points = args.length > 1 ? Integer.parseInt(args[1]) : 3000;
        int frames = args.length > 2 ? Integer.parseInt(args[2]) : 40;
        int w = 1280;
        int h = 800;
        var scene = TestScenes.manyUavs(uavs, points);
        MapView[] holder = new MapView[1];
        SwingUtilities.invokeAndWait(() -> {
            holder[0] = new MapView(new LatestSnapshot(scene), TileSource.disabled());
            holder[0].setSize(w, h);
            holder[0].fitAll();
        });
        MapView map = holder[0];
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        System.out.printf(Locale.ROOT, "full redraws (zoom/pan), %d UAVs x %d-point paths, %dx%d px, %d frames per level%n", uavs,
                points, w, h, frames);
        double rq1 = Double.NaN;
        for (RenderingQuality q : RenderingQuality.values()) {
            long[] nanos = new long[frames];
            SwingUtilities.invokeAndWait(() -> {
                map.setRenderingQuality(q);
                for (int i = 0; i < 5; i++) { // warm-up
                    map.setViewport(map.viewport().pannedBy(i % 2 == 0 ? 1 : -1, 0));
                    paint(map, img, w, h);
                }
                for (int i = 0; i < frames; i++) {
                    map.setViewport(map.viewport().pannedBy(i % 2 == 0 ? 1 : -1, 0)); // defeat the path cache
                    long t0 = System.nanoTime();
                    paint(map, img, w, h);
                    nanos[i] = System.nanoTime() - t0;
                }
            });
            Arrays.sort(nanos);
            double median = nanos[frames / 2] / 1e6;
            double p95 = nanos[(int) Math.min(frames - 1, Math.ceil(frames * 0.95) - 1)] / 1e6;
            if (q == RenderingQuality.RQ1) {
                rq1 = median;
            }
            System.out.printf(Locale.ROOT, "%s  median %7.2f ms  p95 %7.2f ms  x%.2f of RQ1  (%s fps max)%n", q,
                    median, p95, median / rq1, Math.round(1000 / median));
        }
        steadyFrames(uavs, points, frames, w, h, img);
        SwingUtilities.invokeAndWait(map::dispose);
        System.exit(0);
    }

    /**
     * The live case: every frame each UAV's path grows by one point (a 10 Hz snapshot stream), the view stays:
     * only the new segments are drawn into the cached path layer.
     */
    private static void steadyFrames(int uavs, int points, int frames, int w, int h, BufferedImage img)
            throws Exception {
        var base = TestScenes.manyUavs(uavs, points);
        java.util.Map<Integer, org.ardusim.gui.map.PathRecorder> rec = new java.util.HashMap<>();
        for (var e : base.flown().entrySet()) {
            var r = new org.ardusim.gui.map.PathRecorder(0);
            for (int i = 0; i < e.getValue().size(); i++) {
                r.add(e.getValue().eastM(i), e.getValue().northM(i));
            }
            rec.put(e.getKey(), r);
        }
        LatestSnapshot src = new LatestSnapshot(base);
        MapView[] holder = new MapView[1];
        SwingUtilities.invokeAndWait(() -> {
            holder[0] = new MapView(src, TileSource.disabled());
            holder[0].setSize(w, h);
            holder[0].fitAll();
        });
        MapView map = holder[0];
        System.out.println("live frames: one new point per UAV per frame, view unchanged (path layer cached)");
        for (RenderingQuality q : RenderingQuality.values()) {
            long[] nanos = new long[frames];
            for (int f = 0; f < frames + 5; f++) {
                java.util.Map<Integer, org.ardusim.gui.map.PathTrack> flown = new java.util.HashMap<>();
                for (var e : rec.entrySet()) {
                    var t = e.getValue().track();
                    e.getValue().add(t.eastM(t.size() - 1) + 0.8, t.northM(t.size() - 1) + 0.3);
                    flown.put(e.getKey(), e.getValue().track());
                }
                long version = 1000L * q.ordinal() + f + 2;
                src.publish(new org.ardusim.gui.map.MapSnapshot(version, base.origin(), base.uavs(), base.planned(),
                        flown, base.wind(), base.collisionRadiusM(), base.drawings()));
                int frame = f;
                SwingUtilities.invokeAndWait(() -> {
                    map.setRenderingQuality(q);
                    map.pull();
                    long t0 = System.nanoTime();
                    paint(map, img, w, h);
                    if (frame >= 5) {
                        nanos[frame - 5] = System.nanoTime() - t0;
                    }
                });
            }
            Arrays.sort(nanos);
            System.out.printf(Locale.ROOT, "%s  median %7.2f ms  p95 %7.2f ms%n", q, nanos[frames / 2] / 1e6,
                    nanos[(int) Math.min(frames - 1, Math.ceil(frames * 0.95) - 1)] / 1e6);
        }
        SwingUtilities.invokeAndWait(map::dispose);
    }

    private static void paint(MapView map, BufferedImage img, int w, int h) {
        Graphics2D g = img.createGraphics();
        map.paintMap(g, w, h);
        g.dispose();
    }
}
