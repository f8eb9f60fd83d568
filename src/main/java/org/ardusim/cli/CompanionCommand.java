package org.ardusim.cli;

import picocli.CommandLine.Command;

@Command(name = "companion", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = "PC companion for real UAVs: list them, send setup and start, emergency actions.")
final class CompanionCommand extends NotYetImplemented {
}
