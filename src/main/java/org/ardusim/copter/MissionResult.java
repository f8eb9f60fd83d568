package org.ardusim.copter;

import java.util.List;
import org.ardusim.mission.MissionItem;

/** The answer to a mission download: the outcome, and the items (seq order, item 0 is ArduPilot's home). */
public record MissionResult(CommandResult result, List<MissionItem> items) {
    public MissionResult {
        items = List.copyOf(items);
    }

    public boolean ok() {
        return result.ok();
    }
}
