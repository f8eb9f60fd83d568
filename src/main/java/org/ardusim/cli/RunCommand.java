package org.ardusim.cli;

import picocli.CommandLine.Command;

@Command(name = "run", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = "Run one experiment headless and write its results folder.")
final class RunCommand extends NotYetImplemented {
}
