package org.ardusim.experiment.remote;

import java.nio.charset.StandardCharsets;
import java.security.GeneralSecurityException;
import java.security.MessageDigest;
import java.util.Arrays;
import javax.crypto.Mac;
import javax.crypto.spec.SecretKeySpec;

/**
 * The shared secret that authenticates control datagrams (HMAC-SHA256, truncated to 16 bytes, over the whole
 * datagram). Made from a passphrase that the companion and every UAV are configured with ({@code uav.controlKey},
 * {@code --key}); without one, the built-in default key, which keeps other programs' datagrams out but not another
 * ArduSim companion: set a passphrase when it matters.
 *
 * <p>The key bytes are SHA-256 of {@code "ardusim-control-v1\0"} followed by the passphrase in UTF-8. The key never
 * appears in {@link #toString()}.
 */
public final class ControlKey {
    /** The passphrase behind {@link #defaultKey()}. */
    public static final String DEFAULT_PASSPHRASE = "ardusim";

    /** Bytes of the truncated HMAC appended to every datagram. */
    static final int MAC_BYTES = 16;

    private static final byte[] DOMAIN = "ardusim-control-v1\0".getBytes(StandardCharsets.UTF_8);
    private static final String HMAC = "HmacSHA256";
    private static final ControlKey DEFAULT = fromPassphrase(DEFAULT_PASSPHRASE);

    private final SecretKeySpec key;
    private final boolean isDefault;

    private ControlKey(byte[] keyBytes, boolean isDefault) {
        this.key = new SecretKeySpec(keyBytes, HMAC);
        this.isDefault = isDefault;
    }

    /** The key derived from {@code passphrase} (non-empty). */
    public static ControlKey fromPassphrase(String passphrase) {
        if (passphrase == null || passphrase.isEmpty()) {
            throw new IllegalArgumentException("control key: the passphrase must not be empty");
        }
        MessageDigest sha = sha256();
        sha.update(DOMAIN);
        sha.update(passphrase.getBytes(StandardCharsets.UTF_8));
        return new ControlKey(sha.digest(), passphrase.equals(DEFAULT_PASSPHRASE));
    }

    /** The key of {@link #DEFAULT_PASSPHRASE}. */
    public static ControlKey defaultKey() {
        return DEFAULT;
    }

    /** Whether this is the built-in default key (the roles warn about it once). */
    public boolean isDefault() {
        return isDefault;
    }

    /** The first {@link #MAC_BYTES} bytes of HMAC-SHA256 over {@code data[offset, offset + length)}. */
    byte[] mac(byte[] data, int offset, int length) {
        Mac m = hmac();
        m.update(data, offset, length);
        return Arrays.copyOf(m.doFinal(), MAC_BYTES);
    }

    /**
     * Whether the last {@link #MAC_BYTES} bytes of {@code data[0, length)} are the MAC of the bytes before them,
     * compared in constant time.
     */
    boolean verify(byte[] data, int length) {
        if (length < MAC_BYTES || length > data.length) {
            return false;
        }
        byte[] expected = mac(data, 0, length - MAC_BYTES);
        return MessageDigest.isEqual(expected, Arrays.copyOfRange(data, length - MAC_BYTES, length));
    }

    private Mac hmac() {
        try {
            Mac m = Mac.getInstance(HMAC);
            m.init(key);
            return m;
        } catch (GeneralSecurityException e) {
            throw new IllegalStateException("the JDK lacks " + HMAC, e);
        }
    }

    private static MessageDigest sha256() {
        try {
            return MessageDigest.getInstance("SHA-256");
        } catch (GeneralSecurityException e) {
            throw new IllegalStateException("the JDK lacks SHA-256", e);
        }
    }

    /** Two keys are equal when their bytes are (compared in constant time). */
    @Override
    public boolean equals(Object o) {
        return o instanceof ControlKey k && MessageDigest.isEqual(key.getEncoded(), k.key.getEncoded());
    }

    @Override
    public int hashCode() {
        return Arrays.hashCode(key.getEncoded());
    }

    @Override
    public String toString() {
        return isDefault ? "ControlKey[default]" : "ControlKey[from passphrase]";
    }
}
