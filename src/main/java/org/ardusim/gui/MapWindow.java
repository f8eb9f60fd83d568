package org.ardusim.gui;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.util.List;
import java.util.Objects;
import javax.swing.JComboBox;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JSplitPane;
import javax.swing.JTabbedPane;
import javax.swing.JToolBar;
import javax.swing.SwingWorker;
import javax.swing.WindowConstants;
import org.ardusim.experiment.config.ExperimentConfig;
import org.ardusim.experiment.config.RenderingQuality;
import org.ardusim.gui.map.LatestSnapshot;
import org.ardusim.gui.map.MapSnapshot;
import org.ardusim.gui.map.MapSource;
import org.ardusim.gui.map.MapView;
import org.ardusim.gui.map.PlannedPath;
import org.ardusim.gui.map.TileSource;
import org.ardusim.mission.MissionFiles;
import org.ardusim.mission.geo.LocalFrame;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * A window with the map, a toolbar (fit all, rendering quality applied live), the UAV status table and the log
 * pane, all fed by one {@link MapSource}. {@link ArduSimGui#launch(ExperimentConfig)} opens it on the planned
 * missions until the runner's main window (controls, status line, results) builds on it: pass the live
 * source to {@link #setSource(MapSource)}.
 */
public final class MapWindow extends JFrame {
    private static final Logger LOG = LoggerFactory.getLogger(MapWindow.class);
    private final LatestSnapshot planned;
    private final MapView map;
    private final UavStatusPanel status;
    private final GuiLogAppender appender;
    private final LogPane log;
    private final JComboBox<RenderingQuality> quality = new JComboBox<>(RenderingQuality.values());
    private final JToolBar bar = new JToolBar();

    /** Shows the planned missions of {@code config}, tiles from {@code tiles}. */
    public MapWindow(ExperimentConfig config, TileSource tiles) {
        super("ArduSim — " + config.protocol().name() + ", " + config.uavs().count() + " UAVs");
        Objects.requireNonNull(tiles, "tiles");
        planned = LatestSnapshot.around(config.home().point());
        map = new MapView(planned, tiles);
        map.setName("map");
        map.setRenderingQuality(config.gui().renderingQuality());
        status = new UavStatusPanel(planned);
        appender = GuiLogAppender.attachToRoot();
        log = new LogPane(appender);

        bar.setFloatable(false);
        bar.add(new JLabel("Rendering quality "));
        quality.setSelectedItem(config.gui().renderingQuality());
        quality.setMaximumSize(new Dimension(90, 30));
        quality.setName("quality");
        quality.addActionListener(e -> map.setRenderingQuality((RenderingQuality) quality.getSelectedItem()));
        bar.add(quality);

        JTabbedPane side = new JTabbedPane();
        side.addTab("UAVs", status);
        side.addTab("Log", log);
        JSplitPane split = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, map, side);
        split.setResizeWeight(1.0);
        getContentPane().add(bar, BorderLayout.NORTH);
        getContentPane().add(split, BorderLayout.CENTER);
        setDefaultCloseOperation(WindowConstants.DISPOSE_ON_CLOSE);
        setSize(1400, 820);
        split.setDividerLocation(1400 - 690);
        setLocationByPlatform(true);
        loadPlanned(config);
    }

    /** Draws (map and table) from a live source from now on. */
    public void setSource(MapSource source) {
        map.setSource(source);
        status.setSource(source);
    }

    /** The toolbar (rendering quality); the experiment window adds its controls here. Event thread. */
    public JToolBar toolbar() {
        return bar;
    }

    /** Puts {@code c} (a status line) along the bottom of the window. Event thread. */
    public void setStatusBar(javax.swing.JComponent c) {
        getContentPane().add(c, BorderLayout.SOUTH);
        revalidate();
    }

    public MapView map() {
        return map;
    }

    public UavStatusPanel status() {
        return status;
    }

    public LogPane log() {
        return log;
    }

    @Override
    public void dispose() {
        map.dispose();
        appender.detach();
        super.dispose();
    }

    private void loadPlanned(ExperimentConfig config) {
        String path = config.missions().path();
        if (path.isBlank()) {
            return;
        }
        LocalFrame frame = new LocalFrame(config.home().point());
        new SwingWorker<List<PlannedPath>, Void>() {
            @Override
            protected List<PlannedPath> doInBackground() throws Exception {
                return PlannedPath.of(MissionFiles.load(java.nio.file.Path.of(path)), frame);
            }

            @Override
            protected void done() {
                try {
                    planned.publish(MapSnapshot.ofPlanned(1, config.home().point(), get()));
                    map.pull();
                } catch (java.util.concurrent.ExecutionException e) {
                    LOG.warn("cannot show the missions of {}: {}", path, e.getCause().getMessage());
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        }.execute();
    }
}
