package org.ardusim.radio;

/**
 * A disc model: a frame reaches a receiver closer than the range (inclusive) and never one
 * farther away.
 */
public final class FixedRangeChannel implements ChannelModel {

    public static final String NAME = "FIXED_RANGE";
    public static final double DEFAULT_RANGE_M = 800.0;

    private final double rangeM;

    public FixedRangeChannel(double rangeM) {
        if (!(rangeM > 0) || !Double.isFinite(rangeM)) {
            throw new IllegalArgumentException("FIXED_RANGE range must be a positive number of metres, got " + rangeM);
        }
        this.rangeM = rangeM;
    }

    @Override
    public String name() {
        return NAME;
    }

    public double rangeM() {
        return rangeM;
    }

    @Override
    public double maxRangeM() {
        return rangeM;
    }

    @Override
    public double lossProbability(double distanceM) {
        return distanceM <= rangeM ? 0.0 : 1.0;
    }

    @Override
    public String toString() {
        return NAME + "(" + rangeM + " m)";
    }
}
