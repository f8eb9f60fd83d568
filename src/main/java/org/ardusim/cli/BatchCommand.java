package org.ardusim.cli;

import picocli.CommandLine.Command;

@Command(name = "batch", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = "Run a sweep of experiments from a batch file, one results folder each plus index.csv.")
final class BatchCommand extends NotYetImplemented {
}
