package org.ardusim.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutionException;
import javax.swing.SwingUtilities;
import org.ardusim.experiment.config.ConfigException;
import org.ardusim.experiment.config.ExperimentConfig;
import org.ardusim.experiment.remote.CompanionStation;
import org.ardusim.gui.ArduSimGui;
import org.ardusim.gui.CompanionWindow;
import org.ardusim.gui.ErrorDialogs;
import org.ardusim.gui.map.TileSource;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * The command line's one door into the {@code gui} package (a layering test holds every other class of
 * {@code cli} to plain packages). The {@code gui} role (also {@code ardusim} with no role when a display exists): the configuration dialog,
 * filled from {@code --config FILE} when given, then the experiment window. Returns when the user is done (the
 * dialog cancelled or the window closed), every thread of the run stopped.
 */
@Command(name = "gui", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = "Open the simulator's graphical interface (configuration dialog, map, results).")
final class GuiCommand implements Callable<Integer> {
    @Option(names = "--config", paramLabel = "FILE", description = "Configuration file (JSON) to fill the dialog.")
    Path configFile;

    @Option(names = "--base-port", paramLabel = "PORT", defaultValue = "5760",
            description = "TCP port of vehicle 0 (vehicle i on PORT + 10·i; 0 = ephemeral ports). Default: ${DEFAULT-VALUE}.")
    int basePort = 5760;

    @Override
    public Integer call() {
        if (!Main.displayAvailable()) {
            System.err.println("ardusim gui: no display found; use 'ardusim run' for a headless experiment");
            return Main.EXIT_USAGE;
        }
        ExperimentConfig initial = ExperimentConfig.defaults();
        String loadError = null;
        if (configFile != null) {
            try {
                initial = ExperimentConfig.load(configFile);
            } catch (ConfigException e) {
                loadError = Main.oneLine(e);
                System.err.println("ardusim gui: " + loadError);
            }
        }
        ArduSimGui.installLookAndFeel();
        if (loadError != null) {
            String reason = loadError;
            try {
                SwingUtilities.invokeAndWait(() -> ErrorDialogs.show(null, "Cannot read the configuration", reason));
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return 130;
            } catch (java.lang.reflect.InvocationTargetException e) {
                return 1;
            }
        }
        try {
            ArduSimGui.launch(initial, basePort).get();
            return 0;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return 130;
        } catch (ExecutionException e) {
            System.err.println("ardusim gui: " + Main.oneLine(e.getCause()));
            return 1;
        }
    }

    /**
     * Opens the companion's window on {@code station} ({@code title} names where its commands go); the future
     * completes when the user closed it. Any thread.
     */
    static java.util.concurrent.CompletableFuture<Void> companionWindow(CompanionStation station, String title) {
        ArduSimGui.installLookAndFeel();
        var closed = new java.util.concurrent.CompletableFuture<Void>();
        SwingUtilities.invokeLater(() -> new CompanionWindow(station, title, TileSource.fromEnvironment(),
                () -> closed.complete(null)).setVisible(true));
        return closed;
    }
}
