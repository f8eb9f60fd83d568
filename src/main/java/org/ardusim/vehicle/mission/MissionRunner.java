package org.ardusim.vehicle.mission;

import java.util.List;
import org.ardusim.mavlink.MavCmd;

/**
 * Mission sequencing, apart from executing commands (as ArduPilot's AP_Mission): which navigation item is current,
 * DO_JUMP repeat counters, and when DO commands run. As AP_Mission's advance_current_nav_cmd, the DO commands
 * between navigation item N and N+1 start when N completes, just before N+1 starts (so a DO_CHANGE_SPEED placed
 * after waypoint 2 applies from the corner at waypoint 2 on, to the leg toward waypoint 3); DO commands after the
 * last navigation item run when it completes. The executor is told what to start.
 */
public final class MissionRunner {
    /** Executes what the runner hands over. */
    public interface Executor {
        void startNav(MissionItem item);

        void runDo(MissionItem item);
    }

    private List<MissionItem> items = List.of();
    private int[] jumpCounts = new int[0];
    private int current = 1;
    private boolean touched;

    /** Installs a new mission (index 0 = home); resets the jump counters and the current item to 1. */
    public void load(List<MissionItem> mission) {
        items = List.copyOf(mission);
        jumpCounts = new int[items.size()];
        current = 1;
        touched = false;
    }

    /**
     * What MISSION_CURRENT reports: 0 until the mission has been started or MISSION_SET_CURRENT was used (as
     * ArduPilot, whose current item is "none" before that), then the current navigation item.
     */
    public int reported() {
        return touched ? current : 0;
    }

    public int current() {
        return current;
    }

    /** MISSION_SET_CURRENT: false when out of range. */
    public boolean setCurrent(int seq) {
        if (seq < 1 || seq >= items.size()) {
            return false;
        }
        current = seq;
        touched = true;
        return true;
    }

    public int size() {
        return items.size();
    }

    public MissionItem item(int seq) {
        return items.get(seq);
    }

    public boolean hasNavItems() {
        for (int i = 1; i < items.size(); i++) {
            if (items.get(i).isNav()) {
                return true;
            }
        }
        return false;
    }

    /**
     * Runs the DO commands from {@code from} on (following jumps) up to the next navigation item, then starts that
     * item; false when the mission is over (after running any trailing DO commands).
     */
    public boolean startFrom(int from, Executor ex) {
        int i = from;
        int guard = 0;
        while (i >= 1 && i < items.size() && guard++ < 10_000) {
            MissionItem it = items.get(i);
            if (it.isNav()) {
                current = i;
                touched = true;
                ex.startNav(it);
                return true;
            }
            if (it.command() == MavCmd.DO_JUMP) {
                int target = (int) it.param1();
                int repeat = (int) it.param2();
                if (repeat < 0 || jumpCounts[i] < repeat) {
                    jumpCounts[i]++;
                    i = target;
                    continue;
                }
            } else {
                ex.runDo(it);
            }
            i++;
        }
        return false;
    }

    /** Moves to the next navigation item after the current one; false when the mission is complete. */
    public boolean advance(Executor ex) {
        return startFrom(current + 1, ex);
    }

    /** The navigation item that {@link #advance} would start, without side effects; null at the end. */
    public MissionItem peekNextNav() {
        return peekNavAfter(current);
    }

    /** The first navigation item after {@code seq} (following jumps, without counting them); null at the end. */
    public MissionItem peekNavAfter(int seq) {
        int s = resolve(seq + 1);
        return s < 0 ? null : items.get(s);
    }

    /** The next navigation item at or after {@code from}, on a copy of the jump counters. */
    private int resolve(int from) {
        int[] counts = jumpCounts.clone();
        int i = from;
        int guard = 0;
        while (i >= 1 && i < items.size() && guard++ < 10_000) {
            MissionItem it = items.get(i);
            if (it.isNav()) {
                return i;
            }
            if (it.command() == MavCmd.DO_JUMP) {
                int target = (int) it.param1();
                int repeat = (int) it.param2();
                if (repeat < 0 || counts[i] < repeat) {
                    counts[i]++;
                    i = target;
                    continue;
                }
            }
            i++;
        }
        return -1;
    }
}
