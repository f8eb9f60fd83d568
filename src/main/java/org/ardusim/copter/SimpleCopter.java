package org.ardusim.copter;

import java.util.List;
import org.ardusim.mavlink.CopterMode;
import org.ardusim.mission.MissionItem;

/**
 * The paper's Table 1 with its boolean returns, for protocol code ported from the original ArduSim: each
 * method blocks, returns whether it worked, and (through the Controller) logs why when it did not. The
 * last failure's full result stays readable through {@link #lastResult()} (per calling thread).
 */
public final class SimpleCopter {
    private final Copter copter;
    private final ThreadLocal<CommandResult> last = ThreadLocal.withInitial(CommandResult::success);

    public SimpleCopter(Copter copter) {
        this.copter = copter;
    }

    /** The full result of this thread's last call. */
    public CommandResult lastResult() {
        return last.get();
    }

    private boolean keep(CommandResult r) {
        last.set(r);
        return r.ok();
    }

    public boolean setParam(String name, double value) {
        return keep(copter.setParam(name, value));
    }

    /** The value, or NaN when it could not be read. */
    public double getParam(String name) {
        ParamResult r = copter.getParam(name);
        last.set(r.result());
        return r.ok() ? r.value() : Double.NaN;
    }

    public boolean setMode(CopterMode mode) {
        return keep(copter.setMode(mode));
    }

    public boolean armEngines() {
        return keep(copter.arm());
    }

    public boolean doTakeOff(double altitudeRelM) {
        return keep(copter.takeOff(altitudeRelM));
    }

    public boolean setSpeed(double speedMps) {
        return keep(copter.setSpeed(speedMps));
    }

    public boolean setCurrentWP(int seq) {
        return keep(copter.setCurrentWaypoint(seq));
    }

    /** Guided goto, blocking until reached. */
    public boolean moveUAV(double latitudeDeg, double longitudeDeg, double altitudeRelM) {
        return keep(copter.moveTo(latitudeDeg, longitudeDeg, altitudeRelM));
    }

    public boolean clearMission() {
        return keep(copter.clearMission());
    }

    /** "Throttle on": mid-stick throttle so the UAV holds its altitude outside AUTO. */
    public boolean setThrottle() {
        return keep(copter.setThrottle(1500));
    }

    public boolean sendWPList(List<MissionItem> items) {
        return keep(copter.sendMission(items));
    }

    /** The vehicle's mission, or null when it could not be read. */
    public List<MissionItem> getWPList() {
        MissionResult r = copter.getMission();
        last.set(r.result());
        return r.ok() ? r.items() : null;
    }
}
