package org.ardusim.radio;

/** The ideal channel: every frame reaches every other UAV, wherever it is. */
public final class UnrestrictedChannel implements ChannelModel {

    public static final String NAME = "UNRESTRICTED";

    @Override
    public String name() {
        return NAME;
    }

    @Override
    public double maxRangeM() {
        return Double.POSITIVE_INFINITY;
    }

    @Override
    public double lossProbability(double distanceM) {
        return 0.0;
    }

    @Override
    public String toString() {
        return NAME;
    }
}
