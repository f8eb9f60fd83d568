package org.ardusim.vehicle;

import java.util.List;

/**
 * The STATUSTEXTs the embedded vehicle sends where ArduCopter SITL 4.7 (V4.7.0-dev 90700977) sends them, with the
 * words SITL uses (recorded by scripts/conformance; sensor-specific ones such as IMU1 and compass texts are not
 * copied, see docs/vehicle.md).
 */
final class ArduCopterTexts {
    /** The banner: at boot, on PARAM_REQUEST_LIST and on MAV_CMD_DO_SEND_BANNER. */
    static final List<String> BANNER = List.of("ArduCopter V4.7.0-dev (90700977)", "Frame: QUAD/PLUS");
    /** When the EKF origin is set and the EKF starts using GPS (the end of the readiness delay). */
    static final List<String> READY = List.of("EKF3 IMU0 origin set", "EKF3 IMU0 is using GPS");
    /** The pre-arm failure while the EKF does not use GPS yet (reported every 30 s and when arming is refused). */
    static final String NOT_READY = "PreArm: EKF3 not started";

    private ArduCopterTexts() {
    }
}
