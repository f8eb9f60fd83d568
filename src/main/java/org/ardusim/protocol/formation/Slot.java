package org.ardusim.protocol.formation;

/**
 * A place in a formation, in metres relative to the master in the master's body frame: {@code rightM} to its
 * right, {@code forwardM} ahead of it. {@link #east}/{@link #north} turn it into local East/North offsets for a
 * master heading.
 */
public record Slot(double rightM, double forwardM) {
    public Slot {
        if (!Double.isFinite(rightM) || !Double.isFinite(forwardM)) {
            throw new IllegalArgumentException("slot offsets must be finite, got " + rightM + ", " + forwardM);
        }
    }

    /** Metres east of the master when it heads {@code headingDeg} (clockwise from north). */
    public double east(double headingDeg) {
        double h = Math.toRadians(headingDeg);
        return rightM * Math.cos(h) + forwardM * Math.sin(h);
    }

    /** Metres north of the master when it heads {@code headingDeg}. */
    public double north(double headingDeg) {
        double h = Math.toRadians(headingDeg);
        return -rightM * Math.sin(h) + forwardM * Math.cos(h);
    }

    /** Distance to the master. */
    public double rangeM() {
        return Math.hypot(rightM, forwardM);
    }

    /** Distance between two slots. */
    public double distanceM(Slot o) {
        return Math.hypot(rightM - o.rightM, forwardM - o.forwardM);
    }
}
