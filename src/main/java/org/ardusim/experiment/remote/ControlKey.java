package org.ardusim.experiment.remote;

/**
 * The shared secret that authenticates control datagrams (HMAC-SHA256, truncated to 16 bytes, over the whole
 * datagram). Made from a passphrase that the companion and every UAV are configured with ({@code uav.controlKey},
 * {@code --key}); without one, the built-in default key, which keeps other programs' datagrams out but not another
 * ArduSim companion: set a passphrase when it matters.
 */
public final class ControlKey {
    /** The passphrase behind {@link #defaultKey()}. */
    public static final String DEFAULT_PASSPHRASE = "ardusim";

    // implementation: helper A

    private ControlKey() {
        throw new UnsupportedOperationException("skeleton");
    }

    /** The key derived from {@code passphrase} (non-empty). */
    public static ControlKey fromPassphrase(String passphrase) {
        throw new UnsupportedOperationException("skeleton");
    }

    /** The key of {@link #DEFAULT_PASSPHRASE}. */
    public static ControlKey defaultKey() {
        throw new UnsupportedOperationException("skeleton");
    }

    /** Whether this is the built-in default key (the roles warn about it once). */
    public boolean isDefault() {
        throw new UnsupportedOperationException("skeleton");
    }
}
