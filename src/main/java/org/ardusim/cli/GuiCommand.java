package org.ardusim.cli;

import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutionException;
import javax.swing.SwingUtilities;
import org.ardusim.experiment.config.ConfigException;
import org.ardusim.experiment.config.ExperimentConfig;
import org.ardusim.experiment.remote.CompanionStation;
import org.ardusim.gui.ArduSimGui;
import org.ardusim.gui.CompanionWindow;
import org.ardusim.gui.map.TileSource;
import picocli.CommandLine;
import picocli.CommandLine.Command;

/**
 * The command line's one door into the {@code gui} package (a layering test holds every other class of
 * {@code cli} to plain packages). The {@code gui} role (also {@code ardusim} with no role when a display exists):
 * the configuration dialog, filled from {@code --config FILE} and the {@link ExperimentFlags} over it, then the
 * experiment window. A bad flag value (or an unreadable configuration file) is one line on standard error and
 * exit 2, before any window opens; what goes wrong once the windows are up is said in a dialog. Returns when the
 * user is done (the dialog cancelled or the window closed), every thread of the run stopped.
 */
@Command(name = "gui", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = "Open the simulator's graphical interface (configuration dialog, map, results). The "
                + "experiment flags fill the configuration dialog; every field can still be changed before Start.",
        footer = {"", "Example:", "  ardusim gui --missions missions/ten --uavs 10 --speedup 5"})
final class GuiCommand implements Callable<Integer> {
    @CommandLine.Mixin
    ConfigFlags flags = new ConfigFlags();

    @Override
    public Integer call() {
        ExperimentConfig initial;
        try {
            initial = flags.config();
            List<String> problems = flags.problemsOfFlags(initial);
            if (!problems.isEmpty()) {
                throw new ConfigException(problems);
            }
        } catch (ConfigException e) {
            System.err.println("ardusim gui: " + RunCommand.singleLine(String.join("; ", e.problems())));
            return Main.EXIT_USAGE;
        }
        if (!Main.displayAvailable()) {
            System.err.println("ardusim gui: no display found; use 'ardusim run' for a headless experiment");
            return Main.EXIT_USAGE;
        }
        try {
            ArduSimGui.launch(initial, flags.experiment.portRule()).get();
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
