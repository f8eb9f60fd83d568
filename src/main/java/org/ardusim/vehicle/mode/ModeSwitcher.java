package org.ardusim.vehicle.mode;

import java.util.EnumMap;
import java.util.Map;
import org.ardusim.mavlink.CopterMode;
import org.ardusim.vehicle.Vehicle;

/**
 * The one place where the flight mode changes: checks → new.init → old.exit → swap. On failure the vehicle stays
 * in its old mode and the reason is returned (the caller reports "Mode change to X failed: reason"). As ArduCopter,
 * the checks apply only while armed: a disarmed vehicle enters any mode it has.
 */
public final class ModeSwitcher {
    private final Vehicle v;
    private final Map<CopterMode, Mode> modes = new EnumMap<>(CopterMode.class);
    private Mode current;

    public ModeSwitcher(Vehicle v) {
        this.v = v;
        add(new ModeStabilize(v));
        add(new ModeAltHold(v));
        add(new ModeAuto(v));
        add(new ModeGuided(v));
        add(new ModeLoiter(v));
        add(new ModeRtl(v));
        add(new ModeLand(v));
        add(new ModeBrake(v));
        current = modes.get(CopterMode.STABILIZE);
    }

    private void add(Mode m) {
        modes.put(m.id(), m);
    }

    public Mode current() {
        return current;
    }

    public boolean supports(CopterMode m) {
        return m != null && modes.containsKey(m);
    }

    /** Switches mode; null on success (also when already in that mode), else the reason it was refused. */
    public String set(CopterMode want) {
        Mode next = want == null ? null : modes.get(want);
        if (next == null) {
            return "mode not supported by the embedded vehicle";
        }
        if (next == current) {
            return null;
        }
        // as Copter::set_mode: disarmed, any mode may be entered (the arming checks come later)
        boolean ignoreChecks = !v.armed();
        if (!ignoreChecks && next.requiresPosition() && !v.hasPosition()) {
            return "requires position";
        }
        String refused = next.init(ignoreChecks);
        if (refused != null) {
            return refused;
        }
        Mode old = current;
        old.exit();
        current = next;
        v.onModeChanged(old, next);
        return null;
    }

    /** The mode object for a mode number (tests and the GCS handler). */
    public Mode get(CopterMode m) {
        return modes.get(m);
    }
}
