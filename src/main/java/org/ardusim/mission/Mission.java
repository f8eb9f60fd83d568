package org.ardusim.mission;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.Optional;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mission.geo.GeoPoint;

/**
 * One UAV's planned mission as read from a file: a name (the file name or the KML Placemark name), the home
 * item (where the UAV stands and takes off; item 0 of a QGC file) and the items after it, in order, as the file
 * gave them (for {@code .waypoints}: an optional TAKEOFF first, waypoints, an optional final LAND or RTL).
 * Immutable; make the vehicle's list from it with {@link MissionPlanner#vehicleItems(Mission, MissionOptions)}.
 */
public record Mission(String name, MissionItem home, List<MissionItem> items) {

    public Mission {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(home, "home");
        items = List.copyOf(items);
    }

    /** Where the UAV starts and takes off: the home position (with its altitude as given by the file). */
    public GeoPoint takeoffPoint() {
        return new GeoPoint(home.latDeg(), home.lonDeg(), home.altM());
    }

    /** The take-off item, if the mission has one (first item after home). */
    public Optional<MissionItem> takeoff() {
        return items.stream().filter(i -> i.command() == MavCmd.NAV_TAKEOFF).findFirst();
    }

    /** The WAYPOINT and SPLINE_WAYPOINT items, in order. */
    public List<MissionItem> waypoints() {
        return items.stream().filter(MissionItem::isWaypoint).toList();
    }

    /** The final LAND or RTL item, if the mission has one. */
    public Optional<MissionItem> end() {
        return items.isEmpty() || !items.get(items.size() - 1).isMissionEnd()
                ? Optional.empty() : Optional.of(items.get(items.size() - 1));
    }

    /**
     * The planned horizontal path for drawing and distance checks: the take-off point followed by every item
     * with a position (altitudes as in the items, relative to home; the first point at altitude 0).
     */
    public List<GeoPoint> path() {
        List<GeoPoint> path = new ArrayList<>();
        path.add(new GeoPoint(home.latDeg(), home.lonDeg(), 0));
        for (MissionItem item : items) {
            if (item.hasPosition()) {
                path.add(item.position());
            }
        }
        return List.copyOf(path);
    }

    /** Length of {@link #path()} over the ground, metres. */
    public double horizontalLengthM() {
        List<GeoPoint> path = path();
        double length = 0;
        for (int i = 1; i < path.size(); i++) {
            length += path.get(i - 1).horizontalDistanceM(path.get(i));
        }
        return length;
    }

    /** The items as a vehicle list with home first (no options applied), e.g. to write the file back. */
    public List<MissionItem> withHome() {
        List<MissionItem> all = new ArrayList<>(items.size() + 1);
        all.add(home);
        all.addAll(items);
        return List.copyOf(all);
    }

    public Mission withName(String newName) {
        return new Mission(newName, home, items);
    }

    @Override
    public String toString() {
        StringBuilder s = new StringBuilder("Mission ").append(name);
        s.append(String.format(Locale.ROOT, ": home %.7f,%.7f, %d items", home.latDeg(), home.lonDeg(), items.size()));
        int shown = 0;
        for (MissionItem item : items) {
            if (shown == 6) {
                s.append(", ...");
                break;
            }
            s.append(shown == 0 ? " [" : ", ").append(item.commandName());
            if (item.hasPosition() || item.command() == MavCmd.NAV_TAKEOFF) {
                s.append(String.format(Locale.ROOT, " %.0f m", item.altM()));
            }
            shown++;
        }
        if (shown > 0) {
            s.append(']');
        }
        return s.toString();
    }
}
