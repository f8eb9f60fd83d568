package org.ardusim.mission.geo;

import java.util.Locale;

/**
 * A UTM grid coordinate: zone 1–60, hemisphere, easting and northing in metres (false easting 500 000 m;
 * false northing 10 000 000 m in the southern hemisphere).
 */
public record UtmCoordinate(int zone, Hemisphere hemisphere, double eastingM, double northingM) {

    /** Which false northing applies. */
    public enum Hemisphere {
        NORTH, SOUTH
    }

    public UtmCoordinate {
        if (zone < 1 || zone > 60) {
            throw new IllegalArgumentException("UTM zone must be 1..60, got " + zone);
        }
        if (hemisphere == null) {
            throw new IllegalArgumentException("UTM hemisphere missing");
        }
        if (!Double.isFinite(eastingM) || !Double.isFinite(northingM)) {
            throw new IllegalArgumentException("UTM easting/northing must be finite");
        }
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "%d%s %.3f E %.3f N", zone, hemisphere == Hemisphere.NORTH ? "N" : "S",
                eastingM, northingM);
    }
}
