package org.ardusim.protocol;

import org.ardusim.copter.CommandResult;
import org.ardusim.copter.Copter;

/**
 * The horizontal speed of GUIDED position moves ({@link Copter#moveTo}), set the way ArduCopter 4.7 keeps it. In
 * GUIDED a position target is flown by the position controller, whose speed limits are read from
 * {@code WPNAV_SPEED} (cm/s) when GUIDED starts and whenever it switches between take-off, position and velocity
 * control; MAV_CMD_DO_CHANGE_SPEED ({@link Copter#setSpeed}) sets them only until the next such switch (the first
 * target after entering GUIDED drops it), and a WPNAV_SPEED changed in flight waits for the next switch too. So a
 * protocol sets WPNAV_SPEED before its GUIDED take-off (or before its first move after one): every later position
 * move flies at that speed. Measured on SITL and on the embedded vehicle alike (docs/vehicle.md, "Speeds in
 * GUIDED"). In AUTO, DO_CHANGE_SPEED sets the navigator's speed for the rest of the mission.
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
