package org.ardusim.sitl;

import java.util.Locale;

/** A SITL start location: {@code --home lat,lon,altAmsl,heading}. */
public record SitlHome(double latDeg, double lonDeg, double altM, double headingDeg) {
    /** ArduSim's default home (Valencia), as in the reference runs. */
    public static final SitlHome VALENCIA = new SitlHome(39.482, -0.346, 10, 0);

    public SitlHome {
        if (!(Math.abs(latDeg) <= 90) || !(Math.abs(lonDeg) <= 180)) {
            throw new IllegalArgumentException("bad home " + latDeg + "," + lonDeg);
        }
    }

    /** The {@code --home} argument. */
    public String arg() {
        return String.format(Locale.ROOT, "%.7f,%.7f,%.2f,%.1f", latDeg, lonDeg, altM, headingDeg);
    }
}
