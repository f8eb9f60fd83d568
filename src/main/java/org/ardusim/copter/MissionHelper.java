package org.ardusim.copter;

import java.util.ArrayList;
import java.util.List;
import java.util.function.IntConsumer;
import org.ardusim.mavlink.CopterMode;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mission.MissionItem;

/**
 * The usual mission sequence on one UAV, for protocol code (blocking calls, on a protocol thread):
 * {@link #load} (clear, send with ArduPilot's home item 0, verify by download, set current 1; the download
 * matches when each field is as sent or as ArduCopter keeps it, {@link ArduCopterMissionRules}),
 * {@link #start} (what ArduCopter 4.x needs to fly a mission from the ground: GUIDED, arm, MISSION_START,
 * which switches to AUTO), {@link #pause} (BRAKE), {@link #resume} (AUTO), {@link #landIfEnded}, and
 * waypoint-reached events. Items are numbered as the vehicle numbers them: the first item given to
 * {@link #load} is seq 1.
 */
public final class MissionHelper {
    private final Copter copter;
    private volatile List<MissionItem> loaded = List.of();

    public MissionHelper(Copter copter) {
        this.copter = copter;
    }

    /** The items last loaded (without the home item). */
    public List<MissionItem> loaded() {
        return loaded;
    }

    /** Clears, uploads {@code items} after a home item, downloads to verify, and makes item 1 current. */
    public CommandResult load(List<MissionItem> items) {
        if (items.isEmpty()) {
            return CommandResult.of(CommandResult.Status.INVALID, "mission has no items");
        }
        CommandResult r = copter.clearMission();
        if (!r.ok()) {
            return r.withContext("load: clear");
        }
        Telemetry t = copter.telemetry();
        double lat = t.hasHome() ? t.homeLatitudeDeg() : t.latitudeDeg();
        double lon = t.hasHome() ? t.homeLongitudeDeg() : t.longitudeDeg();
        double alt = t.hasHome() ? t.homeAltitudeAmslM() : t.altitudeAmslM();
        List<MissionItem> all = new ArrayList<>(items.size() + 1);
        all.add(MissionItem.home(Double.isNaN(lat) ? 0 : lat, Double.isNaN(lon) ? 0 : lon,
                Double.isNaN(alt) ? 0 : alt));
        all.addAll(items);
        r = copter.sendMission(all);
        if (!r.ok()) {
            return r.withContext("load: send");
        }
        MissionResult got = copter.getMission();
        if (!got.ok()) {
            return got.result().withContext("load: verify");
        }
        if (got.items().size() != all.size()) {
            return CommandResult.of(CommandResult.Status.FAILED, "load: verify: vehicle holds "
                    + got.items().size() + " items, " + all.size() + " sent");
        }
        for (int i = 1; i < all.size(); i++) {
            ArduCopterMissionRules.Difference d = ArduCopterMissionRules.difference(all.get(i), got.items().get(i),
                    got.floatPositions());
            if (d != null) {
                return CommandResult.of(CommandResult.Status.FAILED, "load: verify: item " + i + " differs: sent "
                        + all.get(i) + ", vehicle holds " + got.items().get(i) + " (" + d + ")");
            }
        }
        r = copter.setCurrentWaypoint(1);
        if (!r.ok()) {
            return r.withContext("load: set current");
        }
        loaded = List.copyOf(items);
        return CommandResult.success(items.size() + " items loaded");
    }

    /** From the ground: GUIDED, arm, MISSION_START (ArduCopter switches to AUTO and takes off). */
    public CommandResult start() {
        CommandResult r = copter.setMode(CopterMode.GUIDED);
        if (!r.ok()) {
            return r.withContext("start: GUIDED");
        }
        if (!copter.telemetry().armed()) {
            r = copter.arm();
            if (!r.ok()) {
                return r.withContext("start: arm");
            }
        }
        r = copter.command(MavCmd.MISSION_START, 0, 0);
        if (!r.ok()) {
            return r.withContext("start: MISSION_START");
        }
        return copter.telemetry().mode() == CopterMode.AUTO ? r : copter.setMode(CopterMode.AUTO);
    }

    /** Stops where it is (BRAKE); {@link #resume} continues the mission. */
    public CommandResult pause() {
        return copter.setMode(CopterMode.BRAKE);
    }

    public CommandResult resume() {
        return copter.setMode(CopterMode.AUTO);
    }

    /** True when the current item is past the last loaded one, or the last one is within {@code distanceM}. */
    public boolean isEnded(double distanceM) {
        List<MissionItem> items = loaded;
        Telemetry t = copter.telemetry();
        if (items.isEmpty() || t.currentWaypoint() < 0) {
            return false;
        }
        int last = items.size();
        if (t.lastReachedWaypoint() >= last) {
            return true;
        }
        MissionItem lastItem = items.get(last - 1);
        return t.currentWaypoint() == last && lastItem.hasPosition()
                && Geo.distanceM(t.latitudeDeg(), t.longitudeDeg(), lastItem.latDeg(),
                lastItem.lonDeg()) < distanceM;
    }

    /** Lands when the mission has ended ({@link #isEnded}); true when the LAND command was accepted. */
    public boolean landIfEnded(double distanceM) {
        return isEnded(distanceM) && copter.land().ok();
    }

    /** Calls {@code onSeq} (on the link loop: keep it short) for each MISSION_ITEM_REACHED. */
    public CopterListener onWaypointReached(IntConsumer onSeq) {
        CopterListener l = new CopterListener() {
            @Override
            public void onWaypointReached(int uavId, int seq) {
                onSeq.accept(seq);
            }
        };
        copter.addListener(l);
        return l;
    }
}
