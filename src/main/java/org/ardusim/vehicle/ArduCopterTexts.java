package org.ardusim.vehicle;

import java.util.List;
import org.ardusim.mavlink.MavCmd;

/**
 * The STATUSTEXTs the embedded vehicle sends where ArduCopter SITL 4.7 (V4.7.0-dev 90700977) sends them, with the
 * words SITL uses (recorded by scripts/conformance; sensor-specific ones such as IMU1 and compass texts are not
 * copied, see docs/vehicle.md).
 */
final class ArduCopterTexts {
    /** The banner: at boot, on PARAM_REQUEST_LIST and on MAV_CMD_DO_SEND_BANNER. */
    static final List<String> BANNER = List.of("ArduCopter V4.7.0-dev (90700977)", "Frame: QUAD/PLUS");
    /**
     * The pre-arm failure while the EKF does not use GPS yet, as AP_Arming words it while home is not set (its
     * longest phase on SITL); reported as "PreArm: ..." every 30 s and as "Arm: ..." when arming is refused.
     */
    static final String NOT_READY = "AHRS: waiting for home";

    /** What SITL says on reaching a boot stage (its IMU0 texts; SITL's second IMU and SIM texts are not copied). */
    static List<String> boot(BootSequence.Stage stage, double homeAltM) {
        switch (stage) {
            case EKF_STARTING:
                return List.of("ArduPilot Ready", "AHRS: DCM active");
            case EKF_ALIGNED:
                return List.of("EKF3 IMU0 initialised", "AHRS: EKF3 active", "EKF3 IMU0 tilt alignment complete",
                        "EKF3 IMU0 MAG0 initial yaw alignment complete");
            case GPS_FIX:
                return List.of("GPS 1: detected u-blox");
            case READY:
                return List.of("EKF3 IMU0 origin set", "Field Elevation Set: " + Math.round(homeAltM) + "m",
                        "EKF3 IMU0 is using GPS");
            default:
                return List.of();
        }
    }

    /** AP_Mission's {@code Mission_Command::type()} names, for "Mission: N Type". */
    static String commandType(int command) {
        switch (command) {
            case MavCmd.NAV_WAYPOINT: return "WP";
            case MavCmd.NAV_SPLINE_WAYPOINT: return "SplineWP";
            case MavCmd.NAV_RETURN_TO_LAUNCH: return "RTL";
            case MavCmd.NAV_LOITER_UNLIM: return "LoitUnlim";
            case MavCmd.NAV_LOITER_TIME: return "LoitTime";
            case MavCmd.NAV_LOITER_TURNS: return "LoitTurns";
            case MavCmd.NAV_TAKEOFF: return "Takeoff";
            case MavCmd.NAV_LAND: return "Land";
            case MavCmd.NAV_DELAY: return "Delay";
            case MavCmd.CONDITION_DELAY: return "CondDelay";
            case MavCmd.CONDITION_YAW: return "CondYaw";
            case MavCmd.DO_CHANGE_SPEED: return "ChangeSpeed";
            case MavCmd.DO_SET_HOME: return "SetHome";
            case MavCmd.DO_JUMP: return "Jump";
            default: return "?";
        }
    }

    private ArduCopterTexts() {
    }
}
