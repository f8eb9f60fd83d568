package org.ardusim.protocol.mission;

import java.util.List;
import org.ardusim.mission.MissionItem;

/** What the Copter mission helper takes from the planner's list: the items after home (it adds its own home). */
public final class CopterMissionItems {
    private CopterMissionItems() {
    }

    /** The items after the home item 0 of {@link org.ardusim.mission.MissionPlanner#vehicleItems}. */
    public static List<MissionItem> withoutHome(List<MissionItem> vehicleItems) {
        return vehicleItems.isEmpty() ? List.of() : List.copyOf(vehicleItems.subList(1, vehicleItems.size()));
    }
}
