package org.ardusim.vehicle.mode;

import org.ardusim.mavlink.CopterMode;
import org.ardusim.vehicle.Vehicle;

/** RTL (6): climb to the return altitude, fly home, loiter RTL_LOIT_TIME, land and disarm (or hover at RTL_ALT_FINAL). */
public final class ModeRtl extends Mode {
    private static final String[] STATES = java.util.Arrays.stream(RtlNav.State.values())
            .map(x -> "RTL/" + x).toArray(String[]::new);
    private final WpNav wp;
    private final RtlNav rtl;

    ModeRtl(Vehicle v) {
        super(v);
        wp = new WpNav(v);
        rtl = new RtlNav(v, wp);
    }

    @Override
    public CopterMode id() {
        return CopterMode.RTL;
    }

    @Override
    public String init(boolean ignoreChecks) {
        if (!v.homeSet() && !ignoreChecks) {
            return "init failed";
        }
        rtl.start();
        return null;
    }

    @Override
    public void run(double dt) {
        if (!v.armed()) {
            v.groundIdle();
            return;
        }
        rtl.run(dt);
    }

    @Override
    public void exit() {
        rtl.stop();
        wp.stop();
    }

    /** ArduCopter's RTL is landing in its last state only (not in FINAL_DESCENT). */
    @Override
    public boolean isLanding() {
        return rtl.state() == RtlNav.State.LAND;
    }

    /** ArduCopter's RTL returns before its controllers while disarmed: no GUIDED_ENABLED flag then. */
    @Override
    public boolean runsPositionController() {
        return v.armed();
    }

    @Override
    protected boolean hasNavigationSpeeds() {
        return true;
    }

    @Override
    public String state() {
        return STATES[rtl.state().ordinal()];
    }

    @Override
    public boolean requiresPosition() {
        return true;
    }

    @Override
    public boolean allowsArming() {
        return false;
    }

    @Override
    public boolean isAutopilot() {
        return true;
    }
}
