package org.ardusim.vehicle.mode;

import org.ardusim.mavlink.CopterMode;
import org.ardusim.vehicle.Vehicle;

/** LAND (9): descend where it is (LAND_SPEED, faster above LAND_ALT_LOW), disarm on touchdown. */
public final class ModeLand extends Mode {
    private final LandNav land;

    ModeLand(Vehicle v) {
        super(v);
        land = new LandNav(v);
    }

    @Override
    public CopterMode id() {
        return CopterMode.LAND;
    }

    @Override
    public String init(boolean ignoreChecks) {
        v.target().resetTo(v.body());
        land.start(v.body().x, v.body().y, v.hasPosition());
        return null;
    }

    @Override
    public void run(double dt) {
        if (!v.armed()) {
            v.groundIdle();
            return;
        }
        land.run(dt);
    }

    @Override
    public boolean isLanding() {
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
