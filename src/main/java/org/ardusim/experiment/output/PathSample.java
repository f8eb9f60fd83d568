package org.ardusim.experiment.output;

import java.util.Objects;

/**
 * One recorded position of one UAV: a row of {@code path_<id>.csv}. The runner samples telemetry at
 * {@code output.pathSampleRateHz} (4 Hz or better) and turns it into these.
 *
 * @param timeS       experiment time, seconds (the same clock for every UAV; the runner's zero)
 * @param latDeg      latitude, degrees (WGS84)
 * @param lonDeg      longitude, degrees
 * @param altM        altitude above mean sea level, metres
 * @param xM          metres east of the experiment origin ({@code home.*})
 * @param yM          metres north of the origin
 * @param zM          metres above the origin
 * @param speedMps    ground speed reported by the vehicle, m/s ({@code NaN} when unknown)
 * @param headingDeg  heading, degrees clockwise from north
 * @param mode        the flight mode name ({@code GUIDED}, {@code AUTO}, ...), never null
 */
public record PathSample(double timeS, double latDeg, double lonDeg, double altM, double xM, double yM, double zM,
        double speedMps, double headingDeg, String mode) {
    public PathSample {
        Objects.requireNonNull(mode, "mode (use \"\" when unknown)");
        if (!Double.isFinite(timeS)) {
            throw new IllegalArgumentException("sample time must be finite, got " + timeS);
        }
    }
}
