package org.ardusim.copter;

import org.ardusim.mavlink.CopterMode;
import org.ardusim.mavlink.MavLandedState;
import org.ardusim.mavlink.MavModeFlag;
import org.ardusim.mavlink.MavSysStatusSensor;
import org.ardusim.mavlink.MavlinkFrame;
import org.ardusim.mavlink.messages.BatteryStatus;
import org.ardusim.mavlink.messages.EkfStatusReport;
import org.ardusim.mavlink.messages.ExtendedSysState;
import org.ardusim.mavlink.messages.GlobalPositionInt;
import org.ardusim.mavlink.messages.GpsRawInt;
import org.ardusim.mavlink.messages.Heartbeat;
import org.ardusim.mavlink.messages.HomePosition;
import org.ardusim.mavlink.messages.MissionCurrent;
import org.ardusim.mavlink.messages.SysStatus;

/**
 * The telemetry of one UAV under construction, loop-confined: the Controller feeds it the vehicle's messages
 * and publishes {@link #build} as the immutable {@link Telemetry} snapshot. NaN / -1 mean "not received yet".
 * Local metres are east/north of the experiment origin (given, or the first home or position received).
 */
final class TelemetryState {
    private final int uavId;
    private double lat = Double.NaN;
    private double lon = Double.NaN;
    private double altAmsl = Double.NaN;
    private double altRel = Double.NaN;
    private double east = Double.NaN;
    private double north = Double.NaN;
    private final double[] utm = {Double.NaN, Double.NaN, 0};
    private double vn = Double.NaN;
    private double ve = Double.NaN;
    private double vd = Double.NaN;
    private double heading = Double.NaN;
    private CopterMode mode;
    private long customMode = -1;
    private boolean armed;
    private int landedState = MavLandedState.UNDEFINED;
    private double voltage = Double.NaN;
    private int batteryPct = -1;
    private int consumedMah = -1;
    private int currentWp = -1;
    private int missionState = -1;
    private int reachedWp = -1;
    private double homeLat = Double.NaN;
    private double homeLon = Double.NaN;
    private double homeAlt = Double.NaN;
    private double originLat;
    private double originLon;
    private Geo geo;
    private long lastHeartbeat;
    private long positionTime;
    private Readiness readiness = Readiness.UNKNOWN;

    TelemetryState(int uavId, double originLatDeg, double originLonDeg) {
        this.uavId = uavId;
        this.originLat = originLatDeg;
        this.originLon = originLonDeg;
    }

    /** A vehicle HEARTBEAT at {@code nowNanos}: armed flag and custom mode (the mode itself via {@link #mode}). */
    void heartbeat(Heartbeat hb, long nowNanos) {
        lastHeartbeat = Math.max(1, nowNanos); // 0 means never
        armed = (hb.baseMode() & MavModeFlag.SAFETY_ARMED) != 0;
        customMode = hb.customMode();
    }

    /** Sets the mode; returns the previous one when it changed, or {@code m} itself when it did not. */
    CopterMode mode(CopterMode m) {
        CopterMode prev = mode;
        mode = m;
        return prev;
    }

    CopterMode mode() {
        return mode;
    }

    /** The mode for messages: its name, or the raw number when unknown. */
    String modeName() {
        return mode == null ? "mode " + customMode : mode.name();
    }

    /** An accepted mode change, before the next heartbeat confirms it. */
    void acceptedMode(CopterMode m) {
        customMode = m.number();
    }

    void armed(boolean on) {
        armed = on;
    }

    long lastHeartbeatNanos() {
        return lastHeartbeat;
    }

    boolean hasPosition() {
        return positionTime != 0;
    }

    /**
     * A GLOBAL_POSITION_INT; false (and ignored) when it is at 0, 0: ArduPilot sends zeros until its EKF has a
     * position, and the origin and "first position" must not come from those.
     */
    boolean position(GlobalPositionInt p, long nowNanos) {
        if (p.lat() == 0 && p.lon() == 0) {
            return false;
        }
        lat = p.lat() / 1e7;
        lon = p.lon() / 1e7;
        altAmsl = p.alt() / 1000.0;
        altRel = p.relativeAlt() / 1000.0;
        vn = p.vx() / 100.0;
        ve = p.vy() / 100.0;
        vd = p.vz() / 100.0;
        heading = p.hdg() == 65535 ? Double.NaN : p.hdg() / 100.0;
        positionTime = Math.max(1, nowNanos); // 0 means never
        adoptOrigin(lat, lon);
        toLocal();
        Geo.toUtm(lat, lon, utm);
        return true;
    }

    /** Moves the origin of local metres. */
    void origin(double latDeg, double lonDeg) {
        originLat = latDeg;
        originLon = lonDeg;
        geo = new Geo(latDeg, lonDeg);
        if (hasPosition()) {
            toLocal();
        }
    }

    private void toLocal() {
        double[] en = new double[2];
        geo.toLocal(lat, lon, en);
        east = en[0];
        north = en[1];
    }

    void home(double latDeg, double lonDeg, double altAmslM) {
        homeLat = latDeg;
        homeLon = lonDeg;
        homeAlt = altAmslM;
        adoptOrigin(homeLat, homeLon);
    }

    private void adoptOrigin(double la, double lo) {
        if (Double.isNaN(originLat) && !Double.isNaN(la)) {
            originLat = la;
            originLon = lo;
        }
        if (geo == null && !Double.isNaN(originLat)) {
            geo = new Geo(originLat, originLon);
        }
    }

    void missionCurrent(MissionCurrent mc) {
        currentWp = mc.seq();
        missionState = mc.missionState() == 0 ? -1 : mc.missionState();
    }

    void reached(int seq) {
        reachedWp = seq;
    }

    /** The vehicle refused the stream of a readiness source ({@link Readiness#SYS_STATUS}, EKF, GPS). */
    void refusedSource(int source) {
        readiness = readiness.withRefused(source);
    }

    void preArmText(String text) {
        readiness = readiness.withPreArmText(text);
    }

    /**
     * The status messages that only change the snapshot (SYS_STATUS, BATTERY_STATUS, EXTENDED_SYS_STATE,
     * EKF_STATUS_REPORT, GPS_RAW_INT, HOME_POSITION); false for any other message.
     */
    boolean update(MavlinkFrame f) {
        switch (f.msgId()) {
            case SysStatus.ID -> {
                SysStatus s = SysStatus.decode(f.reader());
                voltage = s.voltageBattery() == 65535 ? Double.NaN : s.voltageBattery() / 1000.0;
                batteryPct = s.batteryRemaining();
                boolean known = (s.onboardControlSensorsEnabled() & MavSysStatusSensor.PREARM_CHECK) != 0;
                readiness = readiness.withPreArm(known,
                        known && (s.onboardControlSensorsHealth() & MavSysStatusSensor.PREARM_CHECK) != 0);
            }
            case BatteryStatus.ID -> {
                BatteryStatus b = BatteryStatus.decode(f.reader());
                consumedMah = b.currentConsumed();
                if (b.batteryRemaining() >= 0) {
                    batteryPct = b.batteryRemaining();
                }
            }
            case ExtendedSysState.ID -> landedState = ExtendedSysState.decode(f.reader()).landedState();
            case EkfStatusReport.ID -> readiness = readiness.withEkfFlags(EkfStatusReport.decode(f.reader()).flags());
            case GpsRawInt.ID -> readiness = readiness.withGpsFix(GpsRawInt.decode(f.reader()).fixType());
            case HomePosition.ID -> {
                HomePosition h = HomePosition.decode(f.reader());
                if (h.latitude() != 0 || h.longitude() != 0) { // zeros: home not set yet
                    home(h.latitude() / 1e7, h.longitude() / 1e7, h.altitude() / 1000.0);
                }
            }
            default -> {
                return false;
            }
        }
        return true;
    }

    /** The snapshot now, in Controller state {@code state}; {@code up} when heartbeats flow. */
    Telemetry build(ControllerState state, boolean up) {
        boolean flying = switch (landedState) {
            case MavLandedState.IN_AIR, MavLandedState.TAKEOFF, MavLandedState.LANDING -> true;
            case MavLandedState.ON_GROUND -> false;
            default -> armed && altRel > 0.3;
        };
        return new Telemetry(uavId, state, up, lat, lon, altAmsl, altRel, east, north, utm[0], utm[1], (int) utm[2],
                vn, ve, vd, Math.hypot(vn, ve), heading, mode, customMode, armed, flying, voltage, batteryPct,
                consumedMah, currentWp, missionState, reachedWp, homeLat, homeLon, homeAlt, lastHeartbeat,
                positionTime, readiness);
    }
}
