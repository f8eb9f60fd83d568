package org.ardusim.cli;

import picocli.CommandLine.Command;

@Command(name = "vehicles", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = "Start a fleet of embedded virtual ArduCopters that any ground station can connect to.")
final class VehiclesCommand extends NotYetImplemented {
}
