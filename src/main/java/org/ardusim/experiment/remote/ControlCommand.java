package org.ardusim.experiment.remote;

import org.ardusim.experiment.Emergency;

/** What the PC companion orders: the two lifecycle steps and the three emergency actions. */
public enum ControlCommand {
    SETUP, START, LAND, RTL, RECOVER_CONTROL;

    /** Whether it overrides the protocol (land, RTL, recover control). */
    public boolean isEmergency() {
        return this == LAND || this == RTL || this == RECOVER_CONTROL;
    }

    /** The runner's emergency for an emergency command. */
    public Emergency emergency() {
        return switch (this) {
            case LAND -> Emergency.LAND;
            case RTL -> Emergency.RTL;
            case RECOVER_CONTROL -> Emergency.RECOVER_CONTROL;
            default -> throw new IllegalStateException(this + " is not an emergency");
        };
    }
}
