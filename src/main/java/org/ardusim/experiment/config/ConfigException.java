package org.ardusim.experiment.config;

import java.util.List;

/**
 * A configuration that cannot be read or a value that cannot be set: every problem is one line fit for the
 * user ({@code unknown key 'radio.rnageM' — did you mean 'radio.rangeM'?}); {@link #getMessage()} joins them
 * with new lines. Never carries a stack trace worth showing.
 */
public final class ConfigException extends Exception {
    private final List<String> problems;

    public ConfigException(List<String> problems) {
        super(String.join("\n", problems));
        if (problems.isEmpty()) {
            throw new IllegalArgumentException("a ConfigException needs at least one problem");
        }
        this.problems = List.copyOf(problems);
    }

    public ConfigException(String problem) {
        this(List.of(problem));
    }

    /** Every problem found, one line each, in the order met. */
    public List<String> problems() {
        return problems;
    }
}
