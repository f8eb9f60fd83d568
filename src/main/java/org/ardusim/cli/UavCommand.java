package org.ardusim.cli;

import picocli.CommandLine.Command;

@Command(name = "uav", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = "Run a protocol on a real multicopter (serial flight controller, UDP broadcast radio).")
final class UavCommand extends NotYetImplemented {
}
