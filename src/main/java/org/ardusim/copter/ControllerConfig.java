package org.ardusim.copter;

import java.time.Duration;

/**
 * Settings of one Controller. Defaults follow the MAVLink services: commands 1 s per attempt and 3
 * retries, mission transfers 1.5 s per step and 5 retries; the link is lost after 3 missed 1 Hz heartbeats.
 *
 * @param uavId             ArduSim's UAV number (logs, snapshot)
 * @param targetSysId       vehicle system id; 0 = adopt the first vehicle heartbeat's
 * @param gcsSysId          our system id (255, like a GCS)
 * @param gcsCompId         our component id (190, MAV_COMP_ID_MISSIONPLANNER)
 * @param commandTimeout    wait for a COMMAND_ACK / PARAM_VALUE / MISSION_CURRENT per attempt
 * @param commandRetries    resends after the first attempt
 * @param missionTimeout    wait per mission-protocol step
 * @param missionRetries    resends per mission-protocol step
 * @param heartbeatPeriod   our heartbeat period, also the watchdog tick
 * @param heartbeatsToLose  missed vehicle heartbeats that mean the link is lost
 * @param motionTimeout     longest wait for take-off altitude or a moveTo target
 * @param rcRefresh         resend period of an active RC override (ArduPilot drops it after RC_OVERRIDE_TIME)
 * @param positionIntervalMs GLOBAL_POSITION_INT interval asked for (200 ms = 5 Hz)
 * @param originLatDeg      experiment origin for local metres; NaN = the vehicle's home once known
 * @param originLonDeg      experiment origin longitude
 */
public record ControllerConfig(int uavId, int targetSysId, int gcsSysId, int gcsCompId, Duration commandTimeout,
                               int commandRetries, Duration missionTimeout, int missionRetries,
                               Duration heartbeatPeriod, int heartbeatsToLose, Duration motionTimeout,
                               Duration rcRefresh, int positionIntervalMs, double originLatDeg,
                               double originLonDeg) {

    public static ControllerConfig defaults(int uavId) {
        return new ControllerConfig(uavId, 0, 255, 190, Duration.ofSeconds(1), 3, Duration.ofMillis(1500), 5,
                Duration.ofSeconds(1), 3, Duration.ofMinutes(5), Duration.ofMillis(500), 200, Double.NaN, Double.NaN);
    }

    public ControllerConfig withTargetSysId(int sysId) {
        return new ControllerConfig(uavId, sysId, gcsSysId, gcsCompId, commandTimeout, commandRetries, missionTimeout,
                missionRetries, heartbeatPeriod, heartbeatsToLose, motionTimeout, rcRefresh, positionIntervalMs,
                originLatDeg, originLonDeg);
    }

    public ControllerConfig withOrigin(double latDeg, double lonDeg) {
        return new ControllerConfig(uavId, targetSysId, gcsSysId, gcsCompId, commandTimeout, commandRetries,
                missionTimeout, missionRetries, heartbeatPeriod, heartbeatsToLose, motionTimeout, rcRefresh,
                positionIntervalMs, latDeg, lonDeg);
    }

    public ControllerConfig withTimeouts(Duration command, int cmdRetries, Duration mission, int missRetries) {
        return new ControllerConfig(uavId, targetSysId, gcsSysId, gcsCompId, command, cmdRetries, mission,
                missRetries, heartbeatPeriod, heartbeatsToLose, motionTimeout, rcRefresh, positionIntervalMs,
                originLatDeg, originLonDeg);
    }

    public ControllerConfig withMotionTimeout(Duration d) {
        return new ControllerConfig(uavId, targetSysId, gcsSysId, gcsCompId, commandTimeout, commandRetries,
                missionTimeout, missionRetries, heartbeatPeriod, heartbeatsToLose, d, rcRefresh, positionIntervalMs,
                originLatDeg, originLonDeg);
    }

    public ControllerConfig withHeartbeat(Duration period, int toLose) {
        return new ControllerConfig(uavId, targetSysId, gcsSysId, gcsCompId, commandTimeout, commandRetries,
                missionTimeout, missionRetries, period, toLose, motionTimeout, rcRefresh, positionIntervalMs,
                originLatDeg, originLonDeg);
    }
}
