package org.ardusim.mavlink;

/** Receives each good frame the parser finds, in stream order. */
@FunctionalInterface
public interface FrameHandler {
    void onFrame(MavlinkFrame frame);
}
