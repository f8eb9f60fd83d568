package org.ardusim.radio;

/**
 * Sees every transmission and every per-receiver outcome of a {@link SimulatedMedium}, for logs
 * and offline checks. Called under the medium's lock in timestamp order: implementations must be
 * fast, must not throw and must not call back into the medium.
 */
public interface MediumObserver {

    MediumObserver NONE = new MediumObserver() {};

    /**
     * A frame went on air.
     *
     * @param frameId sequence number of the frame in the medium (0, 1, 2, ...)
     * @param requestNanos when the send was called
     * @param readyNanos when the sender was first allowed to start (own previous frame ended)
     */
    default void onTransmission(long frameId, int sender, int payloadBytes, long requestNanos,
            long readyNanos, long startNanos, long endNanos, boolean waitedOwnFrame, boolean waitedCarrier) {}

    /** The outcome of frame {@code frameId} at {@code receiver} was decided at {@code atNanos}. */
    default void onOutcome(long frameId, int receiver, ReceptionOutcome outcome, long atNanos) {}
}
