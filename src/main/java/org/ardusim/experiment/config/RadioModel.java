package org.ardusim.experiment.config;

/** The UAV-to-UAV channel model (key {@code radio.model}); see docs/config.md. */
public enum RadioModel {
    /** Every frame reaches every UAV, whatever the distance. */
    UNRESTRICTED,
    /** A frame reaches the UAVs closer than {@code radio.rangeM} and no others. */
    FIXED_RANGE,
    /**
     * The paper's measured 802.11a model: loss probability 5.335e-7·x² + 3.395e-5·x at distance x metres,
     * every frame lost from 1350 m.
     */
    WIFI_80211A
}
