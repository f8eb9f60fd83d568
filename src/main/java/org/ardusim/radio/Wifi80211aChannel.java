package org.ardusim.radio;

/**
 * The paper's measured 802.11a (5 GHz, 5 dBi antenna) model: loss probability
 * {@code y = 5.335e-7·x² + 3.395e-5·x} for a distance x in metres, clipped to [0, 1], and 100 %
 * from 1350 m on. The loss is drawn per frame and receiver.
 */
public final class Wifi80211aChannel implements ChannelModel {

    public static final String NAME = "WIFI_80211A";
    public static final double CUTOFF_M = 1350.0;
    static final double A = 5.335e-7;
    static final double B = 3.395e-5;

    @Override
    public String name() {
        return NAME;
    }

    @Override
    public double maxRangeM() {
        return CUTOFF_M;
    }

    @Override
    public double lossProbability(double distanceM) {
        if (distanceM >= CUTOFF_M) {
            return 1.0;
        }
        double x = Math.max(0.0, distanceM);
        double y = A * x * x + B * x;
        return Math.min(1.0, Math.max(0.0, y));
    }

    @Override
    public String toString() {
        return NAME;
    }
}
