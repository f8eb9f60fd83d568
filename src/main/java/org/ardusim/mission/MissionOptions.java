package org.ardusim.mission;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;
import java.util.OptionalDouble;

/**
 * How a planned mission is turned into what a vehicle flies (see {@link MissionPlanner} and docs/missions.md).
 * Every value is checked when the record is made; a bad one throws {@link IllegalArgumentException} with a
 * message fit for the user, e.g. {@code speed must be ≥ 0 m/s, got -3}.
 *
 * @param end                what happens after the last waypoint (default {@link MissionEnd#UNMODIFIED})
 * @param rtlAltitudeM       return altitude above home for RTL, metres (default 15, ArduCopter's RTL_ALT)
 * @param minAltitudeM       waypoints and take-off lower than this above home are raised to it, metres (5)
 * @param altitudeOverrideM  when present, every waypoint and the take-off fly at this altitude above home
 *                           (default: none)
 * @param waypointDelayS     hold time at each waypoint, seconds (0); becomes param1 of every waypoint
 * @param acceptanceRadiusCm a waypoint counts as reached within this horizontal distance, centimetres (200);
 *                           becomes param2 (metres) of every waypoint and the WPNAV_RADIUS parameter
 * @param yawBehavior        heading during the mission (default {@link YawBehavior#FACE_NEXT_WAYPOINT_EXCEPT_RTL})
 * @param speedMps           when present, the ground speed for the whole mission, m/s: a DO_CHANGE_SPEED after
 *                           the take-off (default: none, the vehicle's WPNAV_SPEED; 0 also means no change)
 */
public record MissionOptions(MissionEnd end, double rtlAltitudeM, double minAltitudeM,
        OptionalDouble altitudeOverrideM, double waypointDelayS, double acceptanceRadiusCm, YawBehavior yawBehavior,
        OptionalDouble speedMps) {

    public static final double DEFAULT_RTL_ALTITUDE_M = 15;
    public static final double DEFAULT_MIN_ALTITUDE_M = 5;
    public static final double DEFAULT_ACCEPTANCE_RADIUS_CM = 200;

    public MissionOptions {
        Objects.requireNonNull(end, "mission end");
        Objects.requireNonNull(altitudeOverrideM, "altitude override (use OptionalDouble.empty())");
        Objects.requireNonNull(yawBehavior, "yaw behaviour");
        Objects.requireNonNull(speedMps, "speed (use OptionalDouble.empty())");
        positive("RTL altitude", rtlAltitudeM, "m");
        atLeastZero("minimum altitude", minAltitudeM, "m");
        if (altitudeOverrideM.isPresent()) {
            positive("altitude override", altitudeOverrideM.getAsDouble(), "m");
        }
        atLeastZero("waypoint delay", waypointDelayS, "s");
        atLeastZero("acceptance radius", acceptanceRadiusCm, "cm");
        if (speedMps.isPresent()) {
            atLeastZero("speed", speedMps.getAsDouble(), "m/s");
        }
    }

    /** Every default: file's own ending, RTL at 15 m, minimum 5 m, no override, no delay, 200 cm, yaw 2. */
    public static MissionOptions defaults() {
        return new MissionOptions(MissionEnd.UNMODIFIED, DEFAULT_RTL_ALTITUDE_M, DEFAULT_MIN_ALTITUDE_M,
                OptionalDouble.empty(), 0, DEFAULT_ACCEPTANCE_RADIUS_CM, YawBehavior.FACE_NEXT_WAYPOINT_EXCEPT_RTL,
                OptionalDouble.empty());
    }

    public MissionOptions withEnd(MissionEnd newEnd) {
        return new MissionOptions(newEnd, rtlAltitudeM, minAltitudeM, altitudeOverrideM, waypointDelayS,
                acceptanceRadiusCm, yawBehavior, speedMps);
    }

    public MissionOptions withRtlAltitudeM(double v) {
        return new MissionOptions(end, v, minAltitudeM, altitudeOverrideM, waypointDelayS, acceptanceRadiusCm,
                yawBehavior, speedMps);
    }

    public MissionOptions withMinAltitudeM(double v) {
        return new MissionOptions(end, rtlAltitudeM, v, altitudeOverrideM, waypointDelayS, acceptanceRadiusCm,
                yawBehavior, speedMps);
    }

    public MissionOptions withAltitudeOverrideM(double v) {
        return new MissionOptions(end, rtlAltitudeM, minAltitudeM, OptionalDouble.of(v), waypointDelayS,
                acceptanceRadiusCm, yawBehavior, speedMps);
    }

    public MissionOptions withoutAltitudeOverride() {
        return new MissionOptions(end, rtlAltitudeM, minAltitudeM, OptionalDouble.empty(), waypointDelayS,
                acceptanceRadiusCm, yawBehavior, speedMps);
    }

    public MissionOptions withWaypointDelayS(double v) {
        return new MissionOptions(end, rtlAltitudeM, minAltitudeM, altitudeOverrideM, v, acceptanceRadiusCm,
                yawBehavior, speedMps);
    }

    public MissionOptions withAcceptanceRadiusCm(double v) {
        return new MissionOptions(end, rtlAltitudeM, minAltitudeM, altitudeOverrideM, waypointDelayS, v,
                yawBehavior, speedMps);
    }

    public MissionOptions withYawBehavior(YawBehavior v) {
        return new MissionOptions(end, rtlAltitudeM, minAltitudeM, altitudeOverrideM, waypointDelayS,
                acceptanceRadiusCm, v, speedMps);
    }

    public MissionOptions withSpeedMps(double v) {
        return new MissionOptions(end, rtlAltitudeM, minAltitudeM, altitudeOverrideM, waypointDelayS,
                acceptanceRadiusCm, yawBehavior, OptionalDouble.of(v));
    }

    public MissionOptions withoutSpeed() {
        return new MissionOptions(end, rtlAltitudeM, minAltitudeM, altitudeOverrideM, waypointDelayS,
                acceptanceRadiusCm, yawBehavior, OptionalDouble.empty());
    }

    /**
     * The ArduCopter parameters these options need, in the parameters' own units, to be set before the mission
     * starts: {@code WP_YAW_BEHAVIOR} (0..3), {@code WPNAV_RADIUS} (cm, the acceptance radius, which ArduCopter
     * uses instead of param2), {@code RTL_ALT} (cm, only when {@link #end()} is RTL) and {@code WPNAV_SPEED}
     * (cm/s, only when a speed is set; the DO_CHANGE_SPEED item does the same inside the mission).
     */
    public Map<String, Double> vehicleParameters() {
        Map<String, Double> p = new LinkedHashMap<>();
        p.put("WP_YAW_BEHAVIOR", (double) yawBehavior.paramValue());
        p.put("WPNAV_RADIUS", acceptanceRadiusCm);
        if (end == MissionEnd.RTL) {
            p.put("RTL_ALT", rtlAltitudeM * 100);
        }
        if (speedMps.isPresent() && speedMps.getAsDouble() > 0) {
            p.put("WPNAV_SPEED", speedMps.getAsDouble() * 100);
        }
        return Collections.unmodifiableMap(p);
    }

    private static void atLeastZero(String what, double v, String unit) {
        if (!(v >= 0) || !Double.isFinite(v)) {
            throw new IllegalArgumentException(what + " must be ≥ 0 " + unit + ", got " + show(v));
        }
    }

    private static void positive(String what, double v, String unit) {
        if (!(v > 0) || !Double.isFinite(v)) {
            throw new IllegalArgumentException(what + " must be > 0 " + unit + ", got " + show(v));
        }
    }

    private static String show(double v) {
        return v == Math.rint(v) && Math.abs(v) < 1e15 ? Long.toString((long) v) : Double.toString(v);
    }
}
