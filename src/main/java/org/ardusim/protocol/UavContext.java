package org.ardusim.protocol;

import java.util.Objects;
import java.util.Optional;
import org.ardusim.copter.Copter;
import org.ardusim.mission.Mission;
import org.ardusim.radio.Radio;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * All a protocol sees of one UAV: its id and the number of UAVs, its {@link Copter} (commands and telemetry), its
 * {@link Radio} (broadcast to the others), the experiment {@link Clock}, a logger named after the protocol and the
 * UAV, its planned mission (if the experiment has missions) and {@link #startThread}, the only way a protocol
 * should start a thread: those threads are interrupted and joined at the end of the experiment. The same context
 * is built by the simulator and, on a real multicopter, by the {@code uav} role.
 */
public final class UavContext {
    private final int uavId;
    private final int uavCount;
    private final Copter copter;
    private final Radio radio;
    private final Clock clock;
    private final Mission mission;
    private final ProtocolThreads threads;
    private final Logger log;

    public UavContext(String protocolName, int uavId, int uavCount, Copter copter, Radio radio, Clock clock,
            Optional<Mission> mission, ProtocolThreads threads) {
        if (uavId < 0 || uavId >= uavCount) {
            throw new IllegalArgumentException("UAV id " + uavId + " outside 0.." + (uavCount - 1));
        }
        this.uavId = uavId;
        this.uavCount = uavCount;
        this.copter = Objects.requireNonNull(copter, "copter");
        this.radio = Objects.requireNonNull(radio, "radio");
        this.clock = Objects.requireNonNull(clock, "clock");
        this.mission = mission.orElse(null);
        this.threads = Objects.requireNonNull(threads, "threads");
        this.log = LoggerFactory.getLogger("protocol." + protocolName + ".uav" + uavId);
    }

    public int uavId() {
        return uavId;
    }

    public int uavCount() {
        return uavCount;
    }

    public Copter copter() {
        return copter;
    }

    public Radio radio() {
        return radio;
    }

    public Clock clock() {
        return clock;
    }

    /** Logger {@code protocol.<name>.uav<id>}. */
    public Logger log() {
        return log;
    }

    /** This UAV's planned mission, empty when the experiment has none. */
    public Optional<Mission> mission() {
        return Optional.ofNullable(mission);
    }

    /**
     * Starts a protocol thread (a Talker, a Listener, the logic) named {@code uav<id>-<name>}; it is interrupted
     * and joined when the experiment ends, so its loop must end on {@link InterruptedException} or
     * {@link Thread#isInterrupted()}.
     */
    public Thread startThread(String name, Runnable body) {
        return threads.start("uav" + uavId + "-" + name, body);
    }

    @Override
    public String toString() {
        return "UAV " + uavId + " of " + uavCount;
    }
}
