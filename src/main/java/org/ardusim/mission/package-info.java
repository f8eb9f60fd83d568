/**
 * Missions: the immutable mission model ({@link org.ardusim.mission.Mission},
 * {@link org.ardusim.mission.MissionItem}), the file formats (QGroundControl {@code QGC WPL 110}
 * {@code .waypoints} read and write, Google Earth KML read, folder loading), the mission options and the pure
 * conversion of a parsed mission into the MAVLink item list a vehicle receives
 * ({@link org.ardusim.mission.MissionOptions}, {@link org.ardusim.mission.MissionPlanner}). A malformed file is
 * refused with a {@link org.ardusim.mission.MissionFormatException} naming file, line and what was expected.
 * See docs/missions.md.
 *
 * <p>May import: {@code org.ardusim.mission.geo}, {@code org.ardusim.mavlink} constants ({@code MavCmd},
 * {@code MavFrame}), the JDK (including its XML parser) and SLF4J. Knows nothing about vehicles,
 * controllers, links or protocols: those use it. No static mutable state; every type is immutable or a
 * stateless utility, so it is thread-safe.
 */
package org.ardusim.mission;
