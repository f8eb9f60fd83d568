package org.ardusim.experiment.output;

import java.util.Objects;
import java.util.Optional;

/**
 * A picture of the results after the writer tried to draw it: written to {@code plots/}, or not, and why.
 *
 * @param plot    which picture
 * @param failure why it could not be drawn or written (one line); empty when its PNG is in {@code plots/}
 */
public record DrawnPlot(RunPlots.Plot plot, Optional<String> failure) {
    public DrawnPlot {
        Objects.requireNonNull(plot, "plot");
        Objects.requireNonNull(failure, "failure");
    }

    public boolean written() {
        return failure.isEmpty();
    }
}
