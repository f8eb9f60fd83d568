package org.ardusim.vehicle.param;

import java.util.List;
import java.util.Set;

/** The parameters the embedded vehicle acts on: declared once here with range, unit and doc. */
final class KnownParams {
    private static final int I8 = 2;
    private static final int I16 = 4;
    private static final int I32 = 6;
    private static final int F = 9;
    private static final float BIG = 1e9f;

    /** Parameters whose default here differs on purpose from what SITL reported (none yet). */
    static final Set<String> OWN_DEFAULTS = Set.of();

    static final List<ParamDef> ALL = List.of(
            p("MAV_SYSID", 1, 1, 255, "", "MAVLink system id of this vehicle (ArduPilot before 4.7: SYSID_THISMAV); set per vehicle to i+1", I16),
            p("WPNAV_SPEED", 1000, 10, 2000, "cm/s", "Horizontal speed of waypoint navigation (AUTO, GUIDED legs, RTL return)", F),
            p("WPNAV_SPEED_UP", 250, 10, 1000, "cm/s", "Maximum climb rate in navigated modes (take-off, waypoints)", F),
            p("WPNAV_SPEED_DN", 150, 10, 500, "cm/s", "Maximum descent rate in navigated modes; LAND above LAND_ALT_LOW when LAND_SPEED_HIGH is 0", F),
            p("WPNAV_ACCEL", 250, 50, 500, "cm/s/s", "Horizontal acceleration limit of navigation and position control", F),
            p("WPNAV_ACCEL_Z", 100, 50, 500, "cm/s/s", "Vertical acceleration limit of navigation and position control", F),
            p("WPNAV_JERK", 1, 1, 20, "m/s/s/s", "Jerk of the waypoint S-curves (AUTO and RTL legs); with ATC_INPUT_TC it also sets their snap", F),
            p("WPNAV_RADIUS", 200, 5, 1000, "cm", "Waypoint acceptance radius (when a waypoint has no radius of its own)", F),
            p("PSC_JERK_XY", 5, 1, 20, "m/s/s/s", "Horizontal jerk of position-target shaping (GUIDED goto, LOITER, BRAKE, circling)", F),
            p("PSC_JERK_Z", 5, 5, 50, "m/s/s/s", "Vertical jerk of altitude shaping", F),
            p("PSC_POSXY_P", 1, 0.5f, 2, "1/s", "Horizontal position error to velocity gain", F),
            p("PSC_VELXY_P", 2, 0.1f, 6, "1/s", "Horizontal velocity error to acceleration gain", F),
            p("PSC_VELXY_I", 1, 0.02f, 1, "1/s/s", "Horizontal velocity integrator gain (trims out wind and drag)", F),
            p("PSC_POSZ_P", 1, 1, 3, "1/s", "Vertical position error to climb rate gain", F),
            p("PSC_VELZ_P", 5, 1, 8, "1/s", "Vertical velocity error to acceleration gain", F),
            p("WPNAV_ACCEL_C", 0, 0, 500, "cm/s/s", "Acceleration allowed in the corners of pass-through waypoints; 0 means twice WPNAV_ACCEL", F),
            p("ATC_INPUT_TC", 0.15f, 0, 1, "s", "Attitude input time constant: sets the S-curves' snap, WPNAV_JERK*pi/(2*ATC_INPUT_TC)/2", F),
            p("ATC_ACCEL_R_MAX", 110000, 0, 180000, "cdeg/s/s", "Roll acceleration limit; with ATC_ACCEL_P_MAX bounds the S-curves' snap (0 = none)", F),
            p("ATC_ACCEL_P_MAX", 110000, 0, 180000, "cdeg/s/s", "Pitch acceleration limit; with ATC_ACCEL_R_MAX bounds the S-curves' snap (0 = none)", F),
            p("ATC_RATE_R_MAX", 0, 0, 1080, "deg/s", "Roll rate limit; with ATC_RATE_P_MAX bounds the S-curves' jerk at rate*g (0 = none)", F),
            p("ATC_RATE_P_MAX", 0, 0, 1080, "deg/s", "Pitch rate limit; with ATC_RATE_R_MAX bounds the S-curves' jerk at rate*g (0 = none)", F),
            p("CIRCLE_RADIUS", 1000, 0, 200000, "cm", "Radius of a LOITER_TURNS item whose radius is 0", F),
            p("CIRCLE_RATE", 20, -90, 90, "deg/s", "Turn rate of LOITER_TURNS (capped by the speed the radius allows); the item's sign sets the direction", F),
            p("CIRCLE_OPTIONS", 1, 0, 15, "", "Circling options bitmask (bit 1: face the direction of travel instead of the centre)", I16),
            p("LOIT_SPEED", 1250, 20, 3500, "cm/s", "Maximum horizontal speed in LOITER from the sticks", F),
            p("LOIT_ACC_MAX", 500, 100, 981, "cm/s/s", "Loiter maximum correction acceleration", F),
            p("LOIT_BRK_ACCEL", 250, 25, 250, "cm/s/s", "Loiter braking acceleration when the sticks are released", F),
            p("LAND_SPEED", 50, 30, 200, "cm/s", "Descent rate of the final phase of landing (below LAND_ALT_LOW)", I16),
            p("LAND_SPEED_HIGH", 0, 0, 500, "cm/s", "Descent rate above LAND_ALT_LOW; 0 means WPNAV_SPEED_DN", I16),
            p("LAND_ALT_LOW", 1000, 100, 10000, "cm", "Altitude below which landing slows to LAND_SPEED", I16),
            p("RTL_ALT", 1500, 200, 300000, "cm", "Minimum return altitude of RTL (0 = current altitude)", I32),
            p("RTL_ALT_FINAL", 0, 0, 1000, "cm", "Altitude RTL descends to over home; 0 lands and disarms", I16),
            p("RTL_SPEED", 0, 0, 2000, "cm/s", "Return speed of RTL; 0 means WPNAV_SPEED", I16),
            p("RTL_LOIT_TIME", 5000, 0, 60000, "ms", "Time RTL hovers over home before the final descent", I32),
            p("RTL_CONE_SLOPE", 3, 0, 10, "", "Return altitude limited to slope x distance from home (0 disables; below 0.5 means 0.5)", F),
            p("RTL_CLIMB_MIN", 0, 0, 3000, "cm", "Minimum climb before RTL starts its return", I16),
            p("ANGLE_MAX", 3000, 1000, 8000, "cdeg", "Maximum lean angle: limits horizontal acceleration to g*tan(ANGLE_MAX)", I16),
            p("PILOT_SPEED_UP", 250, 50, 500, "cm/s", "Climb rate at full throttle stick in ALT_HOLD and LOITER", I16),
            p("PILOT_SPEED_DN", 0, 0, 500, "cm/s", "Descent rate at zero throttle stick; 0 means PILOT_SPEED_UP", I16),
            p("PILOT_ACCEL_Z", 250, 50, 500, "cm/s/s", "Vertical acceleration from the throttle stick", I16),
            p("PILOT_TKOFF_ALT", 0, 0, 1000, "cm", "Altitude of a take-off started with the throttle stick", F),
            p("PILOT_Y_RATE", 202.5f, 1, 500, "deg/s", "Yaw rate at full yaw stick; also the yaw slew limit", F),
            p("ATC_SLEW_YAW", 6000, 500, 18000, "cdeg/s", "Maximum yaw rate of autonomous heading changes", F),
            p("DISARM_DELAY", 10, 0, 127, "s", "Disarm after this long landed with motors armed (0 = never)", I8),
            p("FS_THR_ENABLE", 1, 0, 7, "", "Radio failsafe action: 0 off, 1 RTL, 2 continue AUTO, 3 LAND, 4/5 RTL, 6 LAND, 7 BRAKE then LAND", I8),
            p("FS_THR_VALUE", 975, 910, 1100, "PWM", "Throttle PWM below which the radio is considered lost", I16),
            p("FS_OPTIONS", 16, 0, 127, "", "Failsafe options bitmask (bit 0: continue AUTO on radio failsafe)", I32),
            p("BATT_CAPACITY", 3300, 0, BIG, "mAh", "Battery capacity", I32),
            p("BATT_LOW_MAH", 0, 0, BIG, "mAh", "Remaining capacity that triggers BATT_FS_LOW_ACT (0 = off)", F),
            p("BATT_LOW_VOLT", 10.5f, 0, 100, "V", "Voltage that triggers BATT_FS_LOW_ACT after BATT_LOW_TIMER", F),
            p("BATT_FS_LOW_ACT", 0, 0, 7, "", "Low-battery action: 0 none, 1 LAND, 2 RTL, 3 SmartRTL (RTL), 4 SmartRTL or LAND, 5 terminate (LAND)", I8),
            p("BATT_LOW_TIMER", 10, 0, 120, "s", "Voltage must stay low this long before the low-battery failsafe", I8),
            p("SIM_BATT_VOLTAGE", 12.6f, 0, 100, "V", "Full-charge voltage of the simulated battery", F),
            p("SIM_BATT_CAP_AH", 0, 0, 1000, "Ah", "Simulated battery capacity; 0 means BATT_CAPACITY", F),
            p("WP_YAW_BEHAVIOR", 2, 0, 3, "", "Yaw in AUTO/GUIDED: 0 keep, 1 face next waypoint, 2 face next waypoint except RTL, 3 face along track", I8),
            p("GUID_TIMEOUT", 3, 0.1f, 5, "s", "GUIDED velocity/acceleration targets stop the vehicle after this long without an update", F),
            p("RC_OVERRIDE_TIME", 3, -1, 120, "s", "RC_CHANNELS_OVERRIDE values expire after this long (-1 = never)", F),
            p("RC3_MIN", 1000, 800, 2200, "PWM", "Throttle channel minimum", I16),
            p("RC3_MAX", 2000, 800, 2200, "PWM", "Throttle channel maximum", I16),
            p("RC3_DZ", 30, 0, 200, "PWM", "Throttle dead zone around mid stick", I16),
            p("ARMING_CHECK", 1, 0, BIG, "", "Pre-arm checks bitmask (0 skips all)", I32),
            p("AUTO_OPTIONS", 0, 0, 255, "", "AUTO options bitmask (bit 0: allow arming in AUTO; bit 1: allow take-off without raising throttle)", I32),
            p("SIM_WIND_SPD", 0, 0, 40, "m/s", "Simulated wind speed", F),
            p("SIM_WIND_DIR", 180, 0, 360, "deg", "Direction the simulated wind blows from", F),
            p("SIM_WIND_TURB", 0, 0, 10, "m/s", "Simulated wind turbulence amplitude", F),
            p("SIM_RC_FAIL", 0, 0, 2, "", "Simulated radio failure: 0 none, 1 no pulses, 2 throttle at 950", I8),
            p("SIM_SPEEDUP", 1, 0, 1000, "", "Reported speed-up (the fleet's speed-up is set at start)", F),
            p("MAV1_RAW_SENS", 0, 0, 50, "Hz", "Stream rate of RAW_SENSORS to the GCS link (ArduPilot 3.x-4.6: SR0_RAW_SENS)", I16),
            p("MAV1_EXT_STAT", 0, 0, 50, "Hz", "Stream rate of SYS_STATUS, GPS_RAW_INT, MISSION_CURRENT", I16),
            p("MAV1_RC_CHAN", 0, 0, 50, "Hz", "Stream rate of RC_CHANNELS", I16),
            p("MAV1_POSITION", 0, 0, 50, "Hz", "Stream rate of GLOBAL_POSITION_INT, LOCAL_POSITION_NED", I16),
            p("MAV1_EXTRA1", 0, 0, 50, "Hz", "Stream rate of ATTITUDE", I16),
            p("MAV1_EXTRA2", 0, 0, 50, "Hz", "Stream rate of VFR_HUD", I16),
            p("MAV1_EXTRA3", 0, 0, 50, "Hz", "Stream rate of SYSTEM_TIME, BATTERY_STATUS, EKF_STATUS_REPORT, EXTENDED_SYS_STATE", I16),
            p("MAV1_PARAMS", 0, 0, 50, "Hz", "Stream rate of parameters (the list is sent as fast as the link allows)", I16),
            p("MAV1_ADSB", 0, 0, 50, "Hz", "Stream rate of ADSB (nothing is sent)", I16));

    private static ParamDef p(String name, float def, float min, float max, String unit, String doc, int type) {
        return new ParamDef(name, def, min, max, unit, doc, type, true);
    }

    private KnownParams() {
    }
}
