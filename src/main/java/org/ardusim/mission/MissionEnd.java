package org.ardusim.mission;

/** What a vehicle does after the last waypoint. */
public enum MissionEnd {
    /** Keep the file's ending: its final LAND or RETURN_TO_LAUNCH if it has one, else hover at the last waypoint. */
    UNMODIFIED,
    /** Land at the last waypoint (the file's own ending, if any, is replaced). */
    LAND,
    /** Return to launch and land there, at the RTL altitude of the options (the file's own ending is replaced). */
    RTL
}
