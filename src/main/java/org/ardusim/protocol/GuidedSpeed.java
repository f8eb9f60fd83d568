package org.ardusim.protocol;

import org.ardusim.copter.CommandResult;
import org.ardusim.copter.Copter;

/**
 * The horizontal speed of GUIDED position moves ({@link Copter#moveTo}), set the way ArduCopter honours it: its
 * {@code WPNAV_SPEED} parameter (cm/s). MAV_CMD_DO_CHANGE_SPEED ({@link Copter#setSpeed}) does not do it in GUIDED:
 * ArduCopter 4.7 applies it there to the position controller only (ModeGuided::set_speed_xy_cms), which a
 * position target does not use — the waypoint navigator flies it at WPNAV_SPEED, re-read when the parameter
 * changes (AC_WPNav::update_wpnav). In AUTO, DO_CHANGE_SPEED does set the navigator's speed.
 */
public final class GuidedSpeed {
    /** ArduCopter's range of WPNAV_SPEED, cm/s. */
    public static final double MIN_CMS = 20;
    public static final double MAX_CMS = 2000;

    private GuidedSpeed() {
    }

    /** Sets the speed of GUIDED moves to {@code speedMps} (clamped to WPNAV_SPEED's range). Blocking. */
    public static CommandResult set(Copter c, double speedMps) {
        return c.setParam("WPNAV_SPEED", Math.max(MIN_CMS, Math.min(MAX_CMS, speedMps * 100)));
    }
}
