package org.ardusim.vehicle.dynamics;

/**
 * A battery drained by a thrust-based current: I = I_hover · (thrust / weight)^1.5 while the motors spin (hover
 * current 15 A, like a 1.5 kg quad), 0.3 A of avionics otherwise. Voltage falls linearly from the full-charge
 * voltage to 83 % of it as capacity is used, minus an internal-resistance sag.
 */
public final class Battery {
    public static final double HOVER_CURRENT_A = 15.0;
    public static final double IDLE_CURRENT_A = 0.3;
    private static final double INTERNAL_OHM = 0.02;
    private double consumedMah;
    private double currentA;
    private double voltageV = 12.6;
    private double energyWh;

    public void step(double thrustOverWeight, boolean motorsOn, double fullVoltage, double capacityMah, double dt) {
        currentA = motorsOn ? HOVER_CURRENT_A * Math.pow(Math.max(0, thrustOverWeight), 1.5) + IDLE_CURRENT_A : IDLE_CURRENT_A;
        consumedMah += currentA * dt / 3.6;
        double frac = capacityMah > 0 ? Math.min(1, consumedMah / capacityMah) : 0;
        voltageV = Math.max(0, fullVoltage * (1 - 0.17 * frac) - currentA * INTERNAL_OHM);
        energyWh += voltageV * currentA * dt / 3600;
    }

    public double consumedMah() {
        return consumedMah;
    }

    public double currentA() {
        return currentA;
    }

    public double voltageV() {
        return voltageV;
    }

    public double energyWh() {
        return energyWh;
    }

    /** Remaining percentage 0..100 of {@code capacityMah}. */
    public int remainingPercent(double capacityMah) {
        if (capacityMah <= 0) {
            return -1;
        }
        return (int) Math.max(0, Math.round(100 * (1 - consumedMah / capacityMah)));
    }
}
