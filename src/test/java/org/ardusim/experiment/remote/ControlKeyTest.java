package org.ardusim.experiment.remote;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.util.Arrays;
import java.util.HexFormat;
import javax.crypto.Mac;
import javax.crypto.spec.SecretKeySpec;
import org.junit.jupiter.api.Test;

class ControlKeyTest {

    @Test
    void theMacIsTruncatedHmacSha256WithTheKeyDerivedFromThePassphrase() throws Exception {
        MessageDigest sha = MessageDigest.getInstance("SHA-256");
        sha.update("ardusim-control-v1\0".getBytes(StandardCharsets.UTF_8));
        sha.update("grüne wiese".getBytes(StandardCharsets.UTF_8));
        Mac hmac = Mac.getInstance("HmacSHA256");
        hmac.init(new SecretKeySpec(sha.digest(), "HmacSHA256"));
        byte[] data = "hello".getBytes(StandardCharsets.UTF_8);
        byte[] expected = Arrays.copyOf(hmac.doFinal(data), 16);

        assertThat(ControlKey.fromPassphrase("grüne wiese").mac(data, 0, data.length)).isEqualTo(expected);
    }

    @Test
    void differentPassphrasesGiveDifferentMacs() {
        byte[] data = {1, 2, 3};
        assertThat(ControlKey.fromPassphrase("a").mac(data, 0, 3))
                .isNotEqualTo(ControlKey.fromPassphrase("b").mac(data, 0, 3));
        assertThat(ControlKey.fromPassphrase("a")).isEqualTo(ControlKey.fromPassphrase("a"))
                .isNotEqualTo(ControlKey.fromPassphrase("b"));
    }

    @Test
    void theDefaultKeyIsTheDefaultPassphrasesAndKnowsIt() {
        assertThat(ControlKey.defaultKey().isDefault()).isTrue();
        assertThat(ControlKey.fromPassphrase(ControlKey.DEFAULT_PASSPHRASE)).isEqualTo(ControlKey.defaultKey());
        assertThat(ControlKey.fromPassphrase(ControlKey.DEFAULT_PASSPHRASE).isDefault()).isTrue();
        assertThat(ControlKey.fromPassphrase("s3cret").isDefault()).isFalse();
    }

    @Test
    void anEmptyPassphraseIsRefusedInOneLine() {
        assertThatThrownBy(() -> ControlKey.fromPassphrase(""))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessage("control key: the passphrase must not be empty");
        assertThatThrownBy(() -> ControlKey.fromPassphrase(null)).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void toStringShowsNeitherPassphraseNorKeyBytes() throws Exception {
        ControlKey key = ControlKey.fromPassphrase("s3cret");
        MessageDigest sha = MessageDigest.getInstance("SHA-256");
        sha.update("ardusim-control-v1\0s3cret".getBytes(StandardCharsets.UTF_8));
        String hex = HexFormat.of().formatHex(sha.digest());
        assertThat(key.toString()).doesNotContain("s3cret").doesNotContainIgnoringCase(hex.substring(0, 8));
        assertThat(new ControlConfig(java.net.InetAddress.getLoopbackAddress(), 1, null, key).toString())
                .doesNotContain("s3cret");
    }

    @Test
    void verifyAcceptsTheSealedBytesAndNothingElse() {
        ControlKey key = ControlKey.fromPassphrase("x");
        byte[] data = new byte[10 + 16];
        Arrays.fill(data, 0, 10, (byte) 7);
        System.arraycopy(key.mac(data, 0, 10), 0, data, 10, 16);
        assertThat(key.verify(data, data.length)).isTrue();
        assertThat(ControlKey.fromPassphrase("y").verify(data, data.length)).isFalse();
        data[3] ^= 1;
        assertThat(key.verify(data, data.length)).isFalse();
        assertThat(key.verify(new byte[5], 5)).isFalse();
    }
}
