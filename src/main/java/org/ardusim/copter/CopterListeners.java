package org.ardusim.copter;

import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Consumer;
import org.ardusim.mavlink.CopterMode;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The listeners of one Controller: added and removed from any thread, called on the loop; one that throws is
 * logged and the others still hear the event.
 */
final class CopterListeners {
    private static final Logger LOG = LoggerFactory.getLogger(Controller.class);
    private final CopyOnWriteArrayList<CopterListener> list = new CopyOnWriteArrayList<>();
    private final int uavId;

    CopterListeners(int uavId) {
        this.uavId = uavId;
    }

    void add(CopterListener l) {
        list.add(l);
    }

    void remove(CopterListener l) {
        list.remove(l);
    }

    void stateChanged(ControllerState from, ControllerState to) {
        each(l -> l.onStateChanged(uavId, from, to));
    }

    void linkLost(String reason) {
        each(l -> l.onLinkLost(uavId, reason));
    }

    void linkUp() {
        each(l -> l.onLinkUp(uavId));
    }

    void modeChanged(CopterMode from, CopterMode to) {
        each(l -> l.onModeChanged(uavId, from, to));
    }

    void waypointReached(int seq) {
        each(l -> l.onWaypointReached(uavId, seq));
    }

    void heartbeat() {
        each(l -> l.onHeartbeat(uavId));
    }

    void vehicleTime(long timeBootMs) {
        each(l -> l.onVehicleTime(uavId, timeBootMs));
    }

    void statusText(int severity, String text) {
        each(l -> l.onStatusText(uavId, severity, text));
    }

    private void each(Consumer<CopterListener> event) {
        for (CopterListener l : list) {
            try {
                event.accept(l);
            } catch (RuntimeException e) {
                LOG.warn("UAV {}: listener failed", uavId, e);
            }
        }
    }
}
