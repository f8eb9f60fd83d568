package org.ardusim.experiment;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mission.MissionItem;
import org.ardusim.mission.geo.GeoPoint;

/**
 * How far the UAVs are through their missions, for the progress line: waypoints reached of the total, and an
 * estimate of the simulated time each UAV still needs. Built from the item lists the vehicles were given
 * ({@code MissionPlanner.vehicleItems}: item 0 home, then take-off, …), so that MISSION_CURRENT and
 * MISSION_ITEM_REACHED sequence numbers index them.
 *
 * <p>Waypoints reached: per UAV, the WAYPOINT and SPLINE_WAYPOINT items up to the highest item it reported reached
 * (never going back: ArduCopter resets its mission on disarming), all of them once it reports its mission
 * complete.
 *
 * <p>The estimate walks a UAV's remaining items from where it is, with ArduCopter's default limits: each leg from
 * a stop to a stop ({@link #travelS}), horizontally at the cruise speed with WPNAV_ACCEL 2.5 m/s² and WPNAV_JERK
 * 1 m/s³, vertically at WPNAV_SPEED_UP 2.5 m/s or WPNAV_SPEED_DN 1.5 m/s with WPNAV_ACCEL_Z 1 m/s², the slower of
 * the two; the leg being flown starts at speed. DO_CHANGE_SPEED changes the speed; a waypoint's hold time and
 * LOITER_TIME's time are added; LAND descends at WPNAV_SPEED_DN down to LAND_ALT_LOW (10 m) and at LAND_SPEED
 * (0.5 m/s) below; RTL climbs to the RTL altitude, flies home and lands. Every waypoint counts as a stop (a
 * pass-through corner is flown faster) and the land detector's second is left out: the estimate is rough at
 * first and improves as the legs are flown. A UAV on the ground that reached a waypoint (landed, or given up)
 * needs 0. Not thread-safe: the runner's supervisor thread owns it.
 */
public final class MissionProgress {
    static final double CLIMB_MPS = 2.5;
    static final double DESCENT_MPS = 1.5;
    static final double ACCEL_MPS2 = 2.5;
    static final double JERK_MPS3 = 1;
    static final double ACCEL_Z_MPS2 = 1;
    static final double LAND_SPEED_MPS = 0.5;
    static final double LAND_ALT_LOW_M = 10;

    private final List<List<MissionItem>> items;
    private final double cruiseSpeedMps;
    private final double rtlAltitudeM;
    private final int[] highestReached;
    private final boolean[] complete;
    private final int total;

    /**
     * @param vehicleItems   each UAV's items, home first, in UAV order
     * @param cruiseSpeedMps horizontal speed until a DO_CHANGE_SPEED (the mission speed, else the flight speed)
     * @param rtlAltitudeM   the altitude RTL climbs to
     */
    public MissionProgress(List<List<MissionItem>> vehicleItems, double cruiseSpeedMps, double rtlAltitudeM) {
        if (!(cruiseSpeedMps > 0)) {
            throw new IllegalArgumentException("cruise speed must be positive: " + cruiseSpeedMps);
        }
        this.items = new ArrayList<>();
        for (List<MissionItem> l : vehicleItems) {
            items.add(List.copyOf(l));
        }
        this.cruiseSpeedMps = cruiseSpeedMps;
        this.rtlAltitudeM = rtlAltitudeM;
        this.highestReached = new int[items.size()];
        Arrays.fill(highestReached, -1);
        this.complete = new boolean[items.size()];
        int t = 0;
        for (List<MissionItem> l : items) {
            t += waypointsUpTo(l, l.size() - 1);
        }
        this.total = t;
    }

    /** Notes what UAV {@code uav} reports: the last item it reached (-1 none) and whether its mission is done. */
    public void observe(int uav, int lastReachedSeq, boolean missionComplete) {
        if (uav < 0 || uav >= items.size()) {
            return;
        }
        highestReached[uav] = Math.max(highestReached[uav], lastReachedSeq);
        complete[uav] |= missionComplete;
    }

    /** Waypoints of every mission together. */
    public int total() {
        return total;
    }

    /** Waypoints reached so far, every UAV's together. */
    public int reached() {
        int r = 0;
        for (int i = 0; i < items.size(); i++) {
            r += reached(i);
        }
        return r;
    }

    private int reached(int uav) {
        List<MissionItem> l = items.get(uav);
        return complete[uav] ? waypointsUpTo(l, l.size() - 1) : waypointsUpTo(l, highestReached[uav]);
    }

    private static int waypointsUpTo(List<MissionItem> l, int seq) {
        int n = 0;
        for (int s = 1; s <= Math.min(seq, l.size() - 1); s++) {
            if (l.get(s).isWaypoint()) {
                n++;
            }
        }
        return n;
    }

    /**
     * Simulated seconds UAV {@code uav} still needs to end its mission, from {@code position} (altitude above
     * home; null when not known yet: from its home) flying to item {@code currentSeq} (MISSION_CURRENT, -1
     * unknown).
     */
    public double secondsLeft(int uav, GeoPoint position, int currentSeq, boolean flying) {
        if (uav < 0 || uav >= items.size()) {
            return 0;
        }
        List<MissionItem> l = items.get(uav);
        boolean started = highestReached[uav] >= 1 || flying;
        if (complete[uav] || (!flying && reached(uav) > 0) || l.size() < 2) {
            return 0;
        }
        MissionItem home = l.get(0);
        GeoPoint at = position != null ? position : new GeoPoint(home.latDeg(), home.lonDeg(), 0);
        int from = started ? Math.max(1, currentSeq) : 1;
        double speed = cruiseSpeedMps;
        double s = 0;
        boolean moving = started && flying;   // the first leg is already being flown
        for (int seq = from; seq < l.size(); seq++) {
            MissionItem it = l.get(seq);
            switch (it.command()) {
                case MavCmd.NAV_TAKEOFF -> {
                    s += leg(at, at.withAltM(Math.max(at.altM(), it.altM())), speed, moving);
                    at = at.withAltM(Math.max(at.altM(), it.altM()));
                    moving = false;
                }
                case MavCmd.DO_CHANGE_SPEED -> speed = it.param2() > 0 ? it.param2() : speed;
                case MavCmd.NAV_WAYPOINT, MavCmd.NAV_SPLINE_WAYPOINT, MavCmd.NAV_LOITER_TIME -> {
                    GeoPoint to = it.position();
                    s += leg(at, to, speed, moving) + Math.max(0, it.param1());
                    at = to;
                    moving = false;
                }
                case MavCmd.NAV_LAND -> {
                    if (it.hasPosition()) {
                        GeoPoint to = it.position().withAltM(at.altM());
                        s += leg(at, to, speed, moving);
                        at = to;
                    }
                    s += landingS(at.altM());
                    at = at.withAltM(0);
                    moving = false;
                }
                case MavCmd.NAV_RETURN_TO_LAUNCH -> {
                    double altM = Math.max(at.altM(), rtlAltitudeM);
                    s += leg(at, at.withAltM(altM), speed, moving);
                    GeoPoint launch = new GeoPoint(home.latDeg(), home.lonDeg(), altM);
                    s += leg(at.withAltM(altM), launch, speed, false) + landingS(altM);
                    at = launch.withAltM(0);
                    moving = false;
                }
                default -> {
                    // commands without a leg (DO_*, CONDITION_*) take no time here
                }
            }
        }
        return s;
    }

    /**
     * A straight leg ending at a stop: the slower of the horizontal travel at {@code speedMps} and the climb or
     * descent; {@code moving}: it starts at speed (the leg being flown), else from a stop.
     */
    static double leg(GeoPoint from, GeoPoint to, double speedMps, boolean moving) {
        double dz = to.altM() - from.altM();
        double horizontalS = travelS(from.horizontalDistanceM(to), speedMps, ACCEL_MPS2, JERK_MPS3, moving);
        double verticalS = travelS(Math.abs(dz), dz >= 0 ? CLIMB_MPS : DESCENT_MPS, ACCEL_Z_MPS2,
                Double.POSITIVE_INFINITY, moving);
        return Math.max(horizontalS, verticalS);
    }

    /**
     * Time to travel {@code distanceM} and stop, at most {@code speedMps}, accelerating at most {@code accelMps2}
     * with jerk {@code jerkMps3}: the distance at full speed plus the time lost speeding up and slowing down
     * ({@code v/a + a/j} from a stop, half of it when already at speed); a leg too short to reach the speed from a
     * stop peaks at the speed {@code v} where {@code distanceM = v·(v/a + a/j)}.
     */
    static double travelS(double distanceM, double speedMps, double accelMps2, double jerkMps3, boolean moving) {
        if (distanceM <= 0) {
            return 0;
        }
        double rampS = accelMps2 / jerkMps3;
        if (moving) {
            return distanceM / speedMps + (speedMps / accelMps2 + rampS) / 2;
        }
        double v = speedMps;
        if (distanceM < v * (v / accelMps2 + rampS)) {
            // v²/a + v·rampS - d = 0
            v = (-rampS + Math.sqrt(rampS * rampS + 4 * distanceM / accelMps2)) / (2 / accelMps2);
        }
        return distanceM / v + v / accelMps2 + rampS;
    }

    /** ArduCopter's LAND from {@code altM}: WPNAV_SPEED_DN to LAND_ALT_LOW, LAND_SPEED below. */
    static double landingS(double altM) {
        double a = Math.max(0, altM);
        return Math.max(0, a - LAND_ALT_LOW_M) / DESCENT_MPS + Math.min(a, LAND_ALT_LOW_M) / LAND_SPEED_MPS;
    }
}
