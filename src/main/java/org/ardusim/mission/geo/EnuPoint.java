package org.ardusim.mission.geo;

import java.util.Locale;

/** A position in a local East-North-Up frame, metres from the frame's origin. */
public record EnuPoint(double eastM, double northM, double upM) {

    /** Horizontal distance from the origin, metres. */
    public double horizontalM() {
        return Math.hypot(eastM, northM);
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "E %.3f m, N %.3f m, U %.3f m", eastM, northM, upM);
    }
}
