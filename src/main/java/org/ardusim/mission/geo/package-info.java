/**
 * Geodesy for missions and experiments: WGS84 geodetic coordinates ({@link org.ardusim.mission.geo.GeoPoint}),
 * local East-North-Up metres around an experiment origin ({@link org.ardusim.mission.geo.LocalFrame}, exact
 * through Earth-centred Earth-fixed coordinates) and Universal Transverse Mercator grid coordinates
 * ({@link org.ardusim.mission.geo.Utm}, Krüger series to sixth order).
 *
 * <p>Owns: the WGS84 ellipsoid constants and every conversion between these coordinate systems. Pure
 * functions on immutable values; no state, no I/O, thread-safe.
 *
 * <p>May import: the JDK only. Imported by: {@code org.ardusim.mission} and anything above it (copter
 * telemetry, experiment, GUI map).
 */
package org.ardusim.mission.geo;
