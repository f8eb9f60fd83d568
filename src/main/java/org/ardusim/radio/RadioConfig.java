package org.ardusim.radio;

/**
 * How the simulated medium behaves.
 *
 * @param channelModel model name: UNRESTRICTED, FIXED_RANGE or WIFI_80211A
 * @param rangeM range of FIXED_RANGE in metres (ignored by the others)
 * @param carrierSensing a sender waits until no in-range frame is on air
 * @param collisionDetection a receiver loses every frame overlapping another in-range frame
 * @param bufferBytes reception buffer size per UAV; the collision stage holds twice as much
 * @param dcf 802.11 DCF: DIFS plus random backoff before each frame (requires carrier sensing)
 * @param seed root seed of every random stream of the medium
 */
public record RadioConfig(
        String channelModel,
        double rangeM,
        boolean carrierSensing,
        boolean collisionDetection,
        int bufferBytes,
        boolean dcf,
        long seed) {

    public static final int DEFAULT_BUFFER_BYTES = 163_840;

    public RadioConfig {
        ChannelModels.byName(channelModel, rangeM); // validates name and range
        if (bufferBytes < Radio.MAX_PAYLOAD_BYTES) {
            throw new IllegalArgumentException("radio buffer of " + bufferBytes
                    + " bytes is smaller than one maximal frame (" + Radio.MAX_PAYLOAD_BYTES + " bytes)");
        }
        if (dcf && !carrierSensing) {
            throw new IllegalArgumentException(
                    "802.11 DCF needs carrier sensing: enable carrierSensing or disable dcf");
        }
    }

    /** FIXED_RANGE 800 m, carrier sensing and collision detection on, 163840 B buffers, no DCF. */
    public static RadioConfig defaults() {
        return new RadioConfig(FixedRangeChannel.NAME, FixedRangeChannel.DEFAULT_RANGE_M, true, true,
                DEFAULT_BUFFER_BYTES, false, 1L);
    }

    public ChannelModel model() {
        return ChannelModels.byName(channelModel, rangeM);
    }

    public RadioConfig withChannel(String name, double newRangeM) {
        return new RadioConfig(name, newRangeM, carrierSensing, collisionDetection, bufferBytes, dcf, seed);
    }

    public RadioConfig withCarrierSensing(boolean on) {
        return new RadioConfig(channelModel, rangeM, on, collisionDetection, bufferBytes, dcf, seed);
    }

    public RadioConfig withCollisionDetection(boolean on) {
        return new RadioConfig(channelModel, rangeM, carrierSensing, on, bufferBytes, dcf, seed);
    }

    public RadioConfig withBufferBytes(int bytes) {
        return new RadioConfig(channelModel, rangeM, carrierSensing, collisionDetection, bytes, dcf, seed);
    }

    public RadioConfig withDcf(boolean on) {
        return new RadioConfig(channelModel, rangeM, carrierSensing, collisionDetection, bufferBytes, on, seed);
    }

    public RadioConfig withSeed(long newSeed) {
        return new RadioConfig(channelModel, rangeM, carrierSensing, collisionDetection, bufferBytes, dcf, newSeed);
    }
}
