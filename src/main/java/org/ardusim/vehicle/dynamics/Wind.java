package org.ardusim.vehicle.dynamics;

import java.util.SplittableRandom;

/**
 * Wind at the vehicle, as ArduPilot SITL makes it: a steady part from SIM_WIND_SPD / SIM_WIND_DIR (the direction it
 * blows from) that
 *
 * <ul>
 *   <li>is calm for the first 5 s after boot;</li>
 *   <li>follows changes of speed and direction through a low-pass of SIM_WIND_TC = 5 s (cut-off 1/TC Hz, so a
 *       time constant of TC/2π);</li>
 *   <li>weakens near the ground as sqrt(height / 60 m) (SIM_WIND_T 0 with SIM_WIND_T_ALT 60, SITL's defaults:
 *       at 12 m only 45 % of SIM_WIND_SPD blows);</li>
 * </ul>
 * plus turbulence of amplitude SIM_WIND_TURB as first-order filtered Gaussian noise (time constant 2 s) on each axis
 * (not SITL's turbulence model). Deterministic: one random stream per vehicle. The SIM_WIND_TC/T/T_ALT values are
 * fixed at SITL's defaults.
 */
public final class Wind {
    private static final double TURB_TC_S = 2.0;
    private static final double START_DELAY_S = 5.0;
    private static final double CHANGE_TC_S = 5.0;
    private static final double GRADIENT_HEIGHT_M = 60.0;
    private final SplittableRandom random;
    private double tx, ty, tz;
    private double timeS;
    private double speedActive;
    private double fromActiveDeg;
    private double baseX, baseY;
    private double cachedFromDeg = Double.NaN;
    private double cosFrom, sinFrom;
    /** Wind velocity (m/s, the air's motion: north, east, up), at the height of the last {@link #atHeight}. */
    public double wx, wy, wz;

    public Wind(long seed) {
        this.random = new SplittableRandom(seed);
    }

    public void update(double speedMps, double fromDeg, double turbMps, double dt) {
        timeS += dt;
        if (timeS > START_DELAY_S) {
            double alpha = dt / (dt + CHANGE_TC_S / (2 * Math.PI));
            speedActive += (speedMps - speedActive) * alpha;
            fromActiveDeg = wrap180(fromActiveDeg + wrap180(fromDeg - fromActiveDeg) * alpha);
        }
        double s = Math.max(0, speedActive);
        if (s == 0) {
            baseX = baseY = 0;
        } else {
            if (fromActiveDeg != cachedFromDeg) {
                cachedFromDeg = fromActiveDeg;
                double r = Math.toRadians(fromActiveDeg);
                cosFrom = Math.cos(r);
                sinFrom = Math.sin(r);
            }
            baseX = -s * cosFrom;
            baseY = -s * sinFrom;
        }
        if (turbMps > 0) {
            double k = dt / TURB_TC_S;
            double sigma = turbMps * Math.sqrt(2 * k);
            tx += -tx * k + sigma * random.nextGaussian();
            ty += -ty * k + sigma * random.nextGaussian();
            tz += -tz * k + 0.3 * sigma * random.nextGaussian();
        } else {
            tx = ty = tz = 0;
        }
        wx = baseX + tx;
        wy = baseY + ty;
        wz = tz;
    }

    /** Scales the steady wind to the height above the ground (m) the airframe is at. */
    public void atHeight(double heightM) {
        if (baseX == 0 && baseY == 0) {
            return;
        }
        double f = heightM < GRADIENT_HEIGHT_M ? Math.sqrt(Math.max(heightM, 0) / GRADIENT_HEIGHT_M) : 1;
        wx = baseX * f + tx;
        wy = baseY * f + ty;
        wz = tz;
    }

    private static double wrap180(double d) {
        double r = (d + 180) % 360;
        if (r < 0) {
            r += 360;
        }
        return r - 180;
    }
}
