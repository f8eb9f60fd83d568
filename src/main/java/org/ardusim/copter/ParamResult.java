package org.ardusim.copter;

/** The answer to a parameter read: the outcome, and the value when {@link #ok()}. */
public record ParamResult(CommandResult result, String name, double value) {
    public boolean ok() {
        return result.ok();
    }

    @Override
    public String toString() {
        return ok() ? name + "=" + value : name + ": " + result;
    }
}
