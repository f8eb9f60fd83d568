package org.ardusim.vehicle.dynamics;

import java.util.SplittableRandom;

/**
 * Wind at the vehicle: a steady part from SIM_WIND_SPD / SIM_WIND_DIR (the direction it blows from, as in SITL) and
 * turbulence of amplitude SIM_WIND_TURB as first-order filtered Gaussian noise (time constant 2 s) on each axis.
 * Deterministic: one random stream per vehicle.
 */
public final class Wind {
    private static final double TURB_TC_S = 2.0;
    private final SplittableRandom random;
    private double tx, ty, tz;
    /** Wind velocity (m/s, the air's motion: north, east, up). */
    public double wx, wy, wz;

    public Wind(long seed) {
        this.random = new SplittableRandom(seed);
    }

    public void update(double speedMps, double fromDeg, double turbMps, double dt) {
        double r = Math.toRadians(fromDeg);
        double bx = -speedMps * Math.cos(r);
        double by = -speedMps * Math.sin(r);
        if (turbMps > 0) {
            double k = dt / TURB_TC_S;
            double sigma = turbMps * Math.sqrt(2 * k);
            tx += -tx * k + sigma * random.nextGaussian();
            ty += -ty * k + sigma * random.nextGaussian();
            tz += -tz * k + 0.3 * sigma * random.nextGaussian();
        } else {
            tx = ty = tz = 0;
        }
        wx = bx + tx;
        wy = by + ty;
        wz = tz;
    }
}
