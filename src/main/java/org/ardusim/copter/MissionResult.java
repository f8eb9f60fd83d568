package org.ardusim.copter;

import java.util.List;
import org.ardusim.mission.MissionItem;

/**
 * The answer to a mission download: the outcome, and the items (seq order, item 0 is ArduPilot's home).
 *
 * @param floatPositions some item came as a legacy float MISSION_ITEM (an old vehicle answering MISSION_REQUEST_INT
 *                       with it): its latitude and longitude are exact to float32 only, not to 1e-7 degree
 */
public record MissionResult(CommandResult result, List<MissionItem> items, boolean floatPositions) {
    public MissionResult {
        items = List.copyOf(items);
    }

    /** A result whose positions, if any, came as integers. */
    public MissionResult(CommandResult result, List<MissionItem> items) {
        this(result, items, false);
    }

    public boolean ok() {
        return result.ok();
    }
}
