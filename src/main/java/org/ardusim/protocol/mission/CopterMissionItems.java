package org.ardusim.protocol.mission;

import java.util.ArrayList;
import java.util.List;
import org.ardusim.copter.MissionItem;

/**
 * The one adapter from the planner's {@link org.ardusim.mission.MissionItem} to the Copter API's
 * {@link MissionItem} (the two records duplicate each other until they are unified toward the mission one).
 */
public final class CopterMissionItems {
    private CopterMissionItems() {
    }

    public static MissionItem of(org.ardusim.mission.MissionItem i) {
        return new MissionItem(i.command(), i.frame(), (float) i.param1(), (float) i.param2(), (float) i.param3(),
                (float) i.param4(), i.latDeg(), i.lonDeg(), (float) i.altM(), i.autoContinue());
    }

    /** The items after the home item 0 (the MissionHelper adds the vehicle's own home), converted. */
    public static List<MissionItem> withoutHome(List<org.ardusim.mission.MissionItem> vehicleItems) {
        List<MissionItem> out = new ArrayList<>(Math.max(0, vehicleItems.size() - 1));
        for (int k = 1; k < vehicleItems.size(); k++) {
            out.add(of(vehicleItems.get(k)));
        }
        return List.copyOf(out);
    }
}
