package org.ardusim.radio;

/** What became of one frame at one receiver that could have heard it. */
public enum ReceptionOutcome {
    /** Lost by the channel model's draw. */
    LOST_CHANNEL,
    /** The receiver was transmitting during part of the frame's airtime (half duplex). */
    LOST_TRANSMITTING,
    /** Overlapped another in-range frame at this receiver (collision detection on). */
    COLLIDED,
    /** The collision stage or the reception buffer had no room. */
    DROPPED_BUFFER_FULL,
    /** Placed in the reception buffer at the frame's end time. */
    RECEIVED
}
