package org.ardusim.cli;

import picocli.CommandLine.Command;

@Command(name = "gui", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = "Open the simulator's graphical interface (configuration dialog, map, results).")
final class GuiCommand extends NotYetImplemented {
}
