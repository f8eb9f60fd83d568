package org.ardusim.vehicle.mission;

import java.util.ArrayList;
import java.util.List;
import org.ardusim.mavlink.MavCmd;

/**
 * Mission sequencing, apart from executing commands (as ArduPilot's AP_Mission): which navigation item is current,
 * DO_JUMP repeat counters, the DO commands that start together with a navigation command (those that precede it,
 * after the previous navigation command, as AP_Mission's advance runs them), the mission state (stopped, running,
 * complete) that MISSION_CURRENT reports. The executor is told what to start.
 */
public final class MissionRunner {
    /** Executes what the runner hands over. */
    public interface Executor {
        void startNav(MissionItem item);

        void runDo(MissionItem item);

        /** A DO_JUMP was taken for the {@code runs}-th time. */
        default void jumped(MissionItem jump, int runs) {
        }
    }

    /** AP_Mission's mission state: what MISSION_CURRENT's mission_state reports. */
    public enum State { STOPPED, RUNNING, COMPLETE }

    private List<MissionItem> items = List.of();
    private State state = State.STOPPED;
    private int[] jumpCounts = new int[0];
    private int current = 1;
    /** Where a stopped mission resumes when that is not {@link #current}: a DO command chosen by setCurrent, or -1. */
    private int resumeAt = -1;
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
        if (resumeAt >= items.size()) {
            resumeAt = -1;
        }
    }

    /** MISSION_CLEAR_ALL: no items but home, stopped, no current item. */
    public void clear(List<MissionItem> homeOnly) {
        items = List.copyOf(homeOnly);
        jumpCounts = new int[items.size()];
        current = 1;
        resumeAt = -1;
        touched = false;
        state = State.STOPPED;
    }

    public State state() {
        return state;
    }

    /** Disarmed: ArduCopter resets the mission (no current item, jump counters cleared; the state is kept). */
    public void reset() {
        current = 1;
        resumeAt = -1;
        touched = false;
        jumpCounts = new int[items.size()];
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
        return resumeAt > 0 ? resumeAt : current;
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
     * restart"); a mission that is not running becomes stopped there, so that AUTO resumes at that item — as
     * AP_Mission, the current item is then the navigation item at or after it (false when there is none), and a DO
     * command chosen runs first on resuming. A running mission with no navigation item from there is refused too; the
     * mode told of it ends the mission, as AP_Mission's {@code complete()}.
     */
    public boolean setCurrent(int seq) {
        if (seq < 0 || seq >= items.size() || items.size() <= 1) {
            return false;
        }
        if (seq == 0 || state == State.COMPLETE) {
            jumpCounts = new int[items.size()];
        }
        int at = Math.max(1, seq);
        if (state != State.RUNNING) {
            int nav = resolve(at, false);
            if (nav < 0) {
                return false;
            }
            current = nav;
            resumeAt = nav == at ? -1 : at;
            state = State.STOPPED;
        } else {
            if (resolve(at, false) < 0) {
                return false; // AP_Mission completes a running mission that has nothing to fly from there
            }
            current = at;
        }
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
     * Starts the navigation item at or after {@code from} (following jumps); false when the mission is over. As
     * AP_Mission's advance: the DO commands met on the way (those between the previous navigation item and this one)
     * start first, in order, then the navigation item — so a DO_CHANGE_SPEED placed after waypoint N takes effect
     * on the leg from N to N+1.
     */
    public boolean startFrom(int from, Executor ex) {
        resumeAt = -1;
        List<MissionItem> dos = new ArrayList<>();
        int seq = resolve(from, true, dos, ex);
        for (MissionItem d : dos) {
            ex.runDo(d);
        }
        if (seq < 0) {
            state = State.COMPLETE;
            return false;
        }
        state = State.RUNNING;
        current = seq;
        touched = true;
        ex.startNav(items.get(seq));
        return true;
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
        int s = resolve(seq + 1, false);
        return s < 0 ? null : items.get(s);
    }

    private int resolve(int from, boolean commit) {
        return resolve(from, commit, null, null);
    }

    /** The next navigation item from {@code from}, following DO_JUMPs; DO commands met go into {@code dos}. */
    private int resolve(int from, boolean commit, List<MissionItem> dos, Executor ex) {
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
                    if (ex != null) {
                        ex.jumped(it, counts[i]);
                    }
                    i = target;
                    continue;
                }
            } else if (dos != null) {
                dos.add(it);
            }
            i++;
        }
        return -1;
    }
}
