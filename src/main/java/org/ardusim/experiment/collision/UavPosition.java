package org.ardusim.experiment.collision;

/**
 * Where one UAV is at one instant, as the collision detector needs it: local metres around the experiment origin
 * (x east, y north, z up). The runner builds these from telemetry.
 *
 * @param uav                the UAV id (0-based)
 * @param timeS              experiment time of the position, seconds
 * @param xM                 metres east of the origin
 * @param yM                 metres north of the origin
 * @param zM                 metres above the origin
 * @param landingOrOnGround  landing, landed or not yet taken off: such a UAV is never part of a collision
 */
public record UavPosition(int uav, double timeS, double xM, double yM, double zM, boolean landingOrOnGround) {
    public UavPosition {
        if (uav < 0) {
            throw new IllegalArgumentException("UAV id must be ≥ 0, got " + uav);
        }
        if (!Double.isFinite(xM) || !Double.isFinite(yM) || !Double.isFinite(zM)) {
            throw new IllegalArgumentException("UAV " + uav + ": position must be finite, got (" + xM + ", " + yM
                    + ", " + zM + ")");
        }
    }
}
