package org.ardusim.gui;

import com.formdev.flatlaf.FlatLightLaf;
import java.awt.Window;
import java.util.Objects;
import java.util.Optional;
import java.util.function.Consumer;
import javax.swing.SwingUtilities;
import javax.swing.UIManager;
import org.ardusim.experiment.config.ExperimentConfig;
import org.ardusim.gui.map.TileSource;

/**
 * Entry point of the graphical interface. {@link #launch(ExperimentConfig)} is what {@code ardusim gui} calls:
 * it installs the FlatLaf look and shows the configuration dialog; the chosen configuration then goes to the
 * {@code onStart} callback ({@link #launch(ExperimentConfig, Consumer)}) — the experiment runner's main window
 * when wired — or, by default, to a {@link MapWindow} previewing the missions.
 */
public final class ArduSimGui {
    private static volatile boolean lookInstalled;

    private ArduSimGui() {
    }

    /** Installs the FlatLaf light look once (any thread; done on the event thread). */
    public static void installLookAndFeel() {
        if (lookInstalled) {
            return;
        }
        Runnable r = () -> {
            if (!lookInstalled) {
                FlatLightLaf.setup();
                UIManager.put("TabbedPane.showTabSeparators", true);
                UIManager.put("Component.arc", 8);
                UIManager.put("Button.arc", 8);
                UIManager.put("TextComponent.arc", 6);
                lookInstalled = true;
            }
        };
        if (SwingUtilities.isEventDispatchThread()) {
            r.run();
        } else {
            try {
                SwingUtilities.invokeAndWait(r);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            } catch (java.lang.reflect.InvocationTargetException e) {
                throw new IllegalStateException("cannot install the look and feel", e.getCause());
            }
        }
    }

    /**
     * Shows the configuration dialog with {@code initial}; on Start, opens a map window previewing the missions
     * (until the runner's main window is wired in). Returns at once; any thread.
     */
    public static void launch(ExperimentConfig initial) {
        launch(initial, config -> {
            MapWindow w = new MapWindow(config, TileSource.fromEnvironment());
            w.setVisible(true);
        });
    }

    /**
     * Shows the configuration dialog with {@code initial} and hands the configuration chosen (Start) to
     * {@code onStart}, on the event thread; Cancel ends there. Returns at once; any thread.
     */
    public static void launch(ExperimentConfig initial, Consumer<ExperimentConfig> onStart) {
        Objects.requireNonNull(initial, "initial");
        Objects.requireNonNull(onStart, "onStart");
        installLookAndFeel();
        SwingUtilities.invokeLater(() -> configure(null, initial, TileSource.fromEnvironment()).ifPresent(onStart));
    }

    /** Shows the configuration dialog (modal) and returns the chosen configuration. Event thread. */
    public static Optional<ExperimentConfig> configure(Window owner, ExperimentConfig initial, TileSource tiles) {
        installLookAndFeel();
        return new ConfigDialog(owner, initial, tiles).showDialog();
    }
}
