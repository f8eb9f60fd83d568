package org.ardusim.radio;

/**
 * Counters of one UAV's radio (or, summed, of all UAVs). Sender-side counters count this UAV's
 * own frames; receiver-side counters count (frame, receiver) pairs at this UAV as receiver. In
 * simulation every frame that could reach this receiver ends in exactly one bucket:
 * {@code potentiallyReceived = lostChannel + lostTransmitting + collided + droppedBufferFull
 * + delivered + leftInBuffer + inFlight}. docs/radio.md defines each counter precisely.
 *
 * @param sent frames this UAV put on air
 * @param waitedOwnFrame sends that found this UAV's previous frame still on air
 * @param waitedCarrier sends deferred at least once because carrier sensing found the medium busy
 * @param potentiallyReceived frames of other UAVs sent within the channel model's range of this one
 * @param lostChannel of those, lost by the channel model's draw
 * @param lostTransmitting lost because this UAV was transmitting during part of their airtime
 * @param collided lost because their airtime overlapped another in-range frame (collision detection)
 * @param droppedBufferFull dropped because the collision stage or the reception buffer was full
 * @param delivered handed to the protocol by receive or poll
 * @param leftInBuffer received and waiting in the reception buffer, not yet read
 * @param inFlight on air towards this receiver, outcome not decided yet
 * @param foreignIgnored UDP only: datagrams on the port without our magic and version, ignored
 */
public record RadioStats(
        long sent,
        long waitedOwnFrame,
        long waitedCarrier,
        long potentiallyReceived,
        long lostChannel,
        long lostTransmitting,
        long collided,
        long droppedBufferFull,
        long delivered,
        long leftInBuffer,
        long inFlight,
        long foreignIgnored) {

    public static final RadioStats ZERO = new RadioStats(0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0);

    /** Element-wise sum, for totals. */
    public RadioStats plus(RadioStats o) {
        return new RadioStats(
                sent + o.sent,
                waitedOwnFrame + o.waitedOwnFrame,
                waitedCarrier + o.waitedCarrier,
                potentiallyReceived + o.potentiallyReceived,
                lostChannel + o.lostChannel,
                lostTransmitting + o.lostTransmitting,
                collided + o.collided,
                droppedBufferFull + o.droppedBufferFull,
                delivered + o.delivered,
                leftInBuffer + o.leftInBuffer,
                inFlight + o.inFlight,
                foreignIgnored + o.foreignIgnored);
    }

    /** Carrier-sense percentage: sends that had to wait for the medium, over all sends. */
    public double carrierSensePercent() {
        return sent == 0 ? 0.0 : 100.0 * waitedCarrier / sent;
    }

    /**
     * Collision percentage: receptions destroyed by a collision over the receptions whose signal
     * reached the receiver and whose outcome is decided
     * ({@code potentiallyReceived - lostChannel - inFlight}).
     */
    public double collisionPercent() {
        long reached = potentiallyReceived - lostChannel - inFlight;
        return reached <= 0 ? 0.0 : 100.0 * collided / reached;
    }

    /** Sum of the receiver-side outcome buckets; equals {@link #potentiallyReceived()} in simulation. */
    public long outcomesAccounted() {
        return lostChannel + lostTransmitting + collided + droppedBufferFull + delivered + leftInBuffer + inFlight;
    }
}
