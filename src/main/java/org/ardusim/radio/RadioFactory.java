package org.ardusim.radio;

import org.ardusim.time.ExperimentClock;

/** Builds the radios of a simulation or of a real UAV from their configuration. */
public final class RadioFactory {

    private RadioFactory() {}

    /** A simulated medium for {@code uavCount} UAVs; get each UAV's radio with {@code radio(i)}. */
    public static SimulatedMedium simulated(RadioConfig config, int uavCount, PositionSource positions,
            ExperimentClock clock) {
        return new SimulatedMedium(config, uavCount, positions, clock, MediumObserver.NONE);
    }

    /** Same, with an observer of every frame and outcome. */
    public static SimulatedMedium simulated(RadioConfig config, int uavCount, PositionSource positions,
            ExperimentClock clock, MediumObserver observer) {
        return new SimulatedMedium(config, uavCount, positions, clock, observer);
    }

    /** The radio of a real UAV, over UDP broadcast; its waits on the wall clock. */
    public static Radio udp(UdpRadioConfig config) {
        return new UdpRadio(config);
    }

    /** The radio of a real UAV, over UDP broadcast; its waits on {@code clock} (the UAV's experiment clock). */
    public static Radio udp(UdpRadioConfig config, ExperimentClock clock) {
        return new UdpRadio(config, clock);
    }
}
