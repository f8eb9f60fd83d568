package org.ardusim.vehicle;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import org.ardusim.mavlink.CopterMode;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mavlink.MavFrame;
import org.ardusim.vehicle.mission.MissionItem;

/**
 * A lockstep vehicle flying a mission as the fidelity scenarios do (GUIDED take-off, then AUTO from item 1), with
 * its track sampled every step: for navigation tests, no sockets, no wall clock.
 */
final class MissionFlight implements AutoCloseable {
    /** One sample: time (s since AUTO), position (m), speed (m/s), sub-state, current item. */
    record Sample(double t, double x, double y, double z, double vx, double vy, double vz, String state, int seq) {
        double speedXY() {
            return Math.hypot(vx, vy);
        }
    }

    final Fleet fleet;
    final Vehicle v;
    private final List<MissionItem> items = new ArrayList<>();
    final List<Sample> track = new ArrayList<>();

    MissionFlight() throws Exception {
        fleet = Fleet.start(FleetConfig.of(1).withBasePort(0).withLockstep(true).withGpsLockDelayS(0.5));
        v = fleet.vehicle(0);
        fleet.stepSeconds(1);
        items.add(v.homeItem());
    }

    /** Adds an item at (north, east) metres from home, altitude above home. */
    MissionFlight item(int cmd, double north, double east, double alt, float p1, float p3) {
        int lat = north == 0 && east == 0 && cmd == MavCmd.NAV_RETURN_TO_LAUNCH ? 0
                : (int) Math.round(v.latDeg(north) * 1e7);
        int lon = north == 0 && east == 0 && cmd == MavCmd.NAV_RETURN_TO_LAUNCH ? 0
                : (int) Math.round(v.lonDeg(east) * 1e7);
        items.add(new MissionItem(items.size(), MavFrame.GLOBAL_RELATIVE_ALT, cmd, 1, p1, 0, p3, 0, lat, lon,
                (float) alt));
        return this;
    }

    MissionFlight waypoint(double north, double east, double alt) {
        return item(MavCmd.NAV_WAYPOINT, north, east, alt, 0, 0);
    }

    MissionFlight changeSpeed(double mps) {
        items.add(new MissionItem(items.size(), MavFrame.GLOBAL_RELATIVE_ALT, MavCmd.DO_CHANGE_SPEED, 1, 1,
                (float) mps, -1, 0, 0, 0, 0));
        return this;
    }

    MissionFlight rtl() {
        return item(MavCmd.NAV_RETURN_TO_LAUNCH, 0, 0, 0, 0, 0);
    }

    /** Takes off in GUIDED to {@code alt}, switches to AUTO at 97 % of it and flies until disarmed (or maxS). */
    MissionFlight fly(double alt, double maxS, Consumer<Vehicle> beforeTakeoff) {
        v.installMission(items);
        beforeTakeoff.accept(v);
        check(v.setMode(CopterMode.GUIDED));
        check(v.arm(false));
        check(v.modes().current().doUserTakeoff(alt, true) ? null : "take-off refused");
        double limit = 60;
        while (v.body().z - v.homeZ() < 0.97 * alt && limit > 0) {
            fleet.step(1);
            limit -= v.dt();
        }
        v.missionRunner().setCurrent(1);
        check(v.setMode(CopterMode.AUTO));
        double t = 0;
        while (v.armed() && t < maxS) {
            fleet.step(1);
            t += v.dt();
            var b = v.body();
            track.add(new Sample(t, b.x, b.y, b.z - v.homeZ(), b.vx, b.vy, b.vz, v.modes().current().state(),
                    v.missionRunner().reported()));
        }
        return this;
    }

    MissionFlight fly(double alt, double maxS) {
        return fly(alt, maxS, x -> { });
    }

    /** First time (s since AUTO) the current item is {@code seq}; NaN if never. */
    double timeOfItem(int seq) {
        for (Sample s : track) {
            if (s.seq() == seq) {
                return s.t();
            }
        }
        return Double.NaN;
    }

    double duration() {
        return track.isEmpty() ? 0 : track.get(track.size() - 1).t();
    }

    private static void check(String r) {
        if (r != null) {
            throw new IllegalStateException(r);
        }
    }

    @Override
    public void close() throws Exception {
        fleet.close();
    }
}
