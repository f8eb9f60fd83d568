package org.ardusim.mission;

import java.util.ArrayList;
import java.util.List;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mavlink.MavFrame;

/**
 * Turns a planned {@link Mission} and {@link MissionOptions} into the MAVLink item list a vehicle receives:
 * <ol>
 * <li>item 0, home: WAYPOINT, frame GLOBAL, the take-off point with the file's home altitude;</li>
 * <li>TAKEOFF (frame GLOBAL_RELATIVE_ALT, at the current position) to the file's take-off altitude, or to the
 * first waypoint's when the file has none;</li>
 * <li>DO_CHANGE_SPEED to the options' speed, when one (&gt; 0) is set;</li>
 * <li>the file's items in order, all altitudes relative to home (GLOBAL items have the home altitude
 * subtracted), raised to the minimum altitude or replaced by the altitude override; every WAYPOINT and
 * SPLINE_WAYPOINT gets param1 = hold time (the waypoint delay when &gt; 0, else the file's) and
 * param2 = acceptance radius in metres; the file's own DO_CHANGE_SPEED items are dropped when a speed is set;</li>
 * <li>the end: the file's LAND/RTL kept (UNMODIFIED), or replaced by LAND at the last waypoint or by RTL.</li>
 * </ol>
 * A pure function: the same input always yields the same list. docs/missions.md shows an example.
 */
public final class MissionPlanner {

    private MissionPlanner() {
    }

    /**
     * The vehicle's items, home first: what to upload with the MAVLink mission protocol.
     *
     * @throws IllegalArgumentException when the mission has no waypoint (the file readers never return one)
     */
    public static List<MissionItem> vehicleItems(Mission mission, MissionOptions options) {
        if (mission.waypoints().isEmpty()) {
            throw new IllegalArgumentException("mission " + mission.name() + " has no WAYPOINT or SPLINE_WAYPOINT");
        }
        MissionItem home = mission.home();
        double homeAltM = home.altM();
        List<MissionItem> out = new ArrayList<>();
        out.add(MissionItem.home(home.latDeg(), home.lonDeg(), homeAltM));

        MissionItem fileTakeoff = mission.takeoff().orElse(null);
        MissionItem firstWaypoint = mission.waypoints().get(0);
        double takeoffAltM = fileTakeoff != null ? relativeAltM(fileTakeoff, homeAltM)
                : relativeAltM(firstWaypoint, homeAltM);
        MissionItem takeoff = MissionItem.takeoff(altitude(takeoffAltM, options));
        if (fileTakeoff != null) {
            takeoff = takeoff.withParams(fileTakeoff.param1(), fileTakeoff.param2(), fileTakeoff.param3(),
                    fileTakeoff.param4());
        }
        out.add(takeoff);
        boolean speedSet = options.speedMps().isPresent() && options.speedMps().getAsDouble() > 0;
        if (speedSet) {
            out.add(MissionItem.changeSpeed(options.speedMps().getAsDouble()));
        }

        MissionItem lastWithPosition = firstWaypoint;
        List<MissionItem> items = mission.items();
        for (int i = 0; i < items.size(); i++) {
            MissionItem item = items.get(i);
            boolean last = i == items.size() - 1;
            switch (item.command()) {
                case MavCmd.NAV_TAKEOFF -> {
                    // emitted above
                }
                case MavCmd.NAV_WAYPOINT, MavCmd.NAV_SPLINE_WAYPOINT -> {
                    double holdS = options.waypointDelayS() > 0 ? options.waypointDelayS() : item.param1();
                    out.add(relative(item, homeAltM, options)
                            .withParams(holdS, options.acceptanceRadiusCm() / 100.0, item.param3(), item.param4()));
                    lastWithPosition = item;
                }
                case MavCmd.NAV_LOITER_TIME -> {
                    out.add(relative(item, homeAltM, options));
                    lastWithPosition = item;
                }
                case MavCmd.DO_CHANGE_SPEED -> {
                    if (!speedSet) {
                        out.add(item);
                    }
                }
                case MavCmd.NAV_LAND, MavCmd.NAV_RETURN_TO_LAUNCH -> {
                    if (!(last && options.end() != MissionEnd.UNMODIFIED)) {
                        out.add(item.command() == MavCmd.NAV_LAND
                                ? item.withFrame(MavFrame.GLOBAL_RELATIVE_ALT).withAltM(0) : item);
                    }
                }
                default -> out.add(item);
            }
        }
        switch (options.end()) {
            case LAND -> out.add(MissionItem.land(lastWithPosition.latDeg(), lastWithPosition.lonDeg()));
            case RTL -> out.add(MissionItem.returnToLaunch());
            case UNMODIFIED -> {
            }
        }
        return List.copyOf(out);
    }

    private static MissionItem relative(MissionItem item, double homeAltM, MissionOptions options) {
        return item.withFrame(MavFrame.GLOBAL_RELATIVE_ALT).withAltM(altitude(relativeAltM(item, homeAltM), options));
    }

    private static double relativeAltM(MissionItem item, double homeAltM) {
        boolean absolute = item.frame() == MavFrame.GLOBAL || item.frame() == MavFrame.GLOBAL_INT;
        return absolute ? item.altM() - homeAltM : item.altM();
    }

    private static double altitude(double relativeAltM, MissionOptions options) {
        if (options.altitudeOverrideM().isPresent()) {
            return options.altitudeOverrideM().getAsDouble();
        }
        return Math.max(relativeAltM, options.minAltitudeM());
    }
}
