package org.ardusim.vehicle;

/** Where a vehicle boots: latitude and longitude (deg), ground altitude AMSL (m) and heading (deg). */
public record Home(double latDeg, double lonDeg, double altM, double headingDeg) {
    /** ArduSim's default home (Valencia), as SITL's reference runs. */
    public static final Home DEFAULT = new Home(39.482, -0.346, 10, 0);

    public Home {
        if (!(latDeg >= -90 && latDeg <= 90) || !(lonDeg >= -180 && lonDeg <= 180)) {
            throw new IllegalArgumentException("home out of range: " + latDeg + "," + lonDeg);
        }
    }

    /** Parses "LAT,LON[,ALT[,HDG]]". */
    public static Home parse(String s) {
        String[] f = s.split(",");
        if (f.length < 2 || f.length > 4) {
            throw new IllegalArgumentException("home must be LAT,LON[,ALT[,HDG]]: '" + s + "'");
        }
        try {
            return new Home(Double.parseDouble(f[0].trim()), Double.parseDouble(f[1].trim()),
                    f.length > 2 ? Double.parseDouble(f[2].trim()) : 0, f.length > 3 ? Double.parseDouble(f[3].trim()) : 0);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("home must be LAT,LON[,ALT[,HDG]]: '" + s + "'");
        }
    }

    /** This home moved by metres north and east (flat earth). */
    public Home offset(double northM, double eastM) {
        double lat = latDeg + Math.toDegrees(northM / 6378137.0);
        double lon = lonDeg + Math.toDegrees(eastM / (6378137.0 * Math.cos(Math.toRadians(latDeg))));
        return new Home(lat, lon, altM, headingDeg);
    }
}
