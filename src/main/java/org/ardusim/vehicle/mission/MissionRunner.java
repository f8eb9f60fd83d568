package org.ardusim.vehicle.mission;

import java.util.List;
import org.ardusim.mavlink.MavCmd;

/**
 * Mission sequencing, apart from executing commands (as ArduPilot's AP_Mission): which navigation item is current,
 * DO_JUMP repeat counters, and the DO commands that start together with a navigation command (those that follow it
 * up to the next navigation command, as ArduPilot runs them). The executor is told what to start.
 */
public final class MissionRunner {
    /** Executes what the runner hands over. */
    public interface Executor {
        void startNav(MissionItem item);

        void runDo(MissionItem item);
    }

    /** AP_Mission's mission state: what MISSION_CURRENT's mission_state reports. */
    public enum State { STOPPED, RUNNING, COMPLETE }

    private List<MissionItem> items = List.of();
    private State state = State.STOPPED;
    private int[] jumpCounts = new int[0];
    private int current = 1;
    private boolean touched;

    /**
     * Installs a new mission (index 0 = home) and resets the jump counters. As ArduPilot over an upload, the mission
     * state and the current item are kept (the current item falls back to 1 when the new mission is shorter).
     */
    public void load(List<MissionItem> mission) {
        items = List.copyOf(mission);
        jumpCounts = new int[items.size()];
        if (current >= items.size()) {
            current = 1;
            touched = false;
        }
    }

    /** MISSION_CLEAR_ALL: no items but home, stopped, no current item. */
    public void clear(List<MissionItem> homeOnly) {
        items = List.copyOf(homeOnly);
        jumpCounts = new int[items.size()];
        current = 1;
        touched = false;
        state = State.STOPPED;
    }

    public State state() {
        return state;
    }

    /** AUTO was left: a running mission stops (a complete one stays complete). */
    public void stop() {
        if (state == State.RUNNING) {
            state = State.STOPPED;
        }
    }

    /** AUTO resumes where the mission stopped, or from the start when it was complete or never started. */
    public int resumeFrom() {
        if (state == State.COMPLETE) {
            jumpCounts = new int[items.size()];
            return 1;
        }
        return current;
    }

    /**
     * What MISSION_CURRENT reports: 0 until the mission has been started or MISSION_SET_CURRENT was used (as
     * ArduPilot, whose current item is "none" before that), then the current navigation item.
     */
    public int reported() {
        return touched ? current : 0;
    }

    /** AP_Mission's current navigation index: 65535 ("none") before the mission first started. */
    public int currentNavIndex() {
        return touched ? current : 65535;
    }

    public int current() {
        return current;
    }

    /**
     * MISSION_SET_CURRENT: false when out of range or there is no mission. 0 restarts at 1 (ArduPilot: "completely
     * restart"); a mission that is not running becomes stopped there, so that AUTO resumes at that item.
     */
    public boolean setCurrent(int seq) {
        if (seq < 0 || seq >= items.size() || items.size() <= 1) {
            return false;
        }
        if (seq == 0 || state == State.COMPLETE) {
            jumpCounts = new int[items.size()];
        }
        current = Math.max(1, seq);
        touched = true;
        if (state != State.RUNNING) {
            state = State.STOPPED;
        }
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

    /** Starts the navigation item at or after {@code from} (following jumps); false when the mission is over. */
    public boolean startFrom(int from, Executor ex) {
        int seq = resolve(from, true);
        if (seq < 0) {
            state = State.COMPLETE;
            return false;
        }
        state = State.RUNNING;
        current = seq;
        touched = true;
        ex.startNav(items.get(seq));
        for (int i = seq + 1; i < items.size(); i++) {
            MissionItem it = items.get(i);
            if (it.isNav() || it.command() == MavCmd.DO_JUMP) {
                break;
            }
            ex.runDo(it);
        }
        return true;
    }

    /** Moves to the next navigation item after the current one; false when the mission is complete. */
    public boolean advance(Executor ex) {
        return startFrom(current + 1, ex);
    }

    /** The navigation item that {@link #advance} would start, without side effects; null at the end. */
    public MissionItem peekNextNav() {
        int seq = resolve(current + 1, false);
        return seq < 0 ? null : items.get(seq);
    }

    private int resolve(int from, boolean commit) {
        int[] counts = commit ? jumpCounts : jumpCounts.clone();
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
