package org.ardusim.gui.map;

import java.util.List;
import java.util.Objects;
import org.ardusim.mission.Mission;
import org.ardusim.mission.geo.LocalFrame;
import org.ardusim.plot.Track;

/**
 * A planned mission as the map draws it (a dashed line in its UAV's colour): local metres of the waypoints.
 *
 * @param uavId UAV the mission belongs to
 * @param name  mission name (file name), for tooltips and legends
 * @param path  the waypoints, home first
 */
public record PlannedPath(int uavId, String name, PathTrack path) {

    public PlannedPath {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(path, "path");
    }

    /** The planned path of a mission (home, take-off point, waypoints) in the local frame. */
    public static PlannedPath of(int uavId, Mission mission, LocalFrame frame) {
        Track t = Track.of(uavId, mission.path(), frame);
        return new PlannedPath(uavId, mission.name(), PathTrack.of(t.eastM(), t.northM()));
    }

    /** The planned paths of missions, UAV i flying mission i. */
    public static List<PlannedPath> of(List<Mission> missions, LocalFrame frame) {
        return java.util.stream.IntStream.range(0, missions.size())
                .mapToObj(i -> of(i, missions.get(i), frame)).toList();
    }
}
