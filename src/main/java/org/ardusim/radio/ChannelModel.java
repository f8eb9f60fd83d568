package org.ardusim.radio;

import java.util.SplittableRandom;

/**
 * Decides whether one frame reaches one receiver at a given distance. One class per model, chosen
 * by name through {@link ChannelModels#byName(String, double)}.
 *
 * <p>{@link #maxRangeM()} is also the interference and carrier-sensing range: a sender beyond it
 * is neither heard, nor sensed, nor able to collide with anything at that receiver.
 */
public interface ChannelModel {

    /** The name used in configuration files, e.g. {@code FIXED_RANGE}. */
    String name();

    /** Distance beyond which nothing is received; {@link Double#POSITIVE_INFINITY} when unlimited. */
    double maxRangeM();

    /** Probability in [0, 1] that a frame sent over {@code distanceM} is lost. */
    double lossProbability(double distanceM);

    /**
     * One draw for one frame at one receiver. Implementations draw from {@code receiverRandom}
     * exactly once per call whatever the distance, so a receiver's stream advances by one per frame
     * it could hear and never depends on what other receivers draw.
     */
    default boolean delivers(double distanceM, SplittableRandom receiverRandom) {
        double u = receiverRandom.nextDouble();
        return u >= lossProbability(distanceM);
    }

    /** Whether positions matter at all (false only for the unrestricted model). */
    default boolean rangeLimited() {
        return Double.isFinite(maxRangeM());
    }
}
