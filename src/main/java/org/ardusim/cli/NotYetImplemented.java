package org.ardusim.cli;

import java.util.concurrent.Callable;
import picocli.CommandLine;

/** Base of a role that a later piece of work fills: says so and exits with {@link Main#EXIT_USAGE}, never 0. */
abstract class NotYetImplemented implements Callable<Integer> {
    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        System.err.println("ardusim " + (spec == null ? "" : spec.name()) + ": not implemented yet");
        return Main.EXIT_USAGE;
    }
}
