package org.ardusim.experiment.realuav;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import org.ardusim.experiment.RealUavConfig;
import org.ardusim.experiment.config.ConfigException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class RealUavConfigTest {
    @TempDir
    Path dir;

    @Test
    void defaultsAreThePiUartAt57600WithNoBroadcastAddress() {
        RealUavConfig c = RealUavConfig.defaults();
        assertThat(c.serialPort()).isEqualTo("/dev/ttyAMA0");
        assertThat(c.baud()).isEqualTo(57_600);
        assertThat(c.radioPort()).isEqualTo(14_650);
        assertThat(c.broadcast()).isNull();
        assertThat(c.startNow()).isFalse();
        assertThatThrownBy(c::broadcastAddress).hasMessage(RealUavConfig.BROADCAST_MISSING);
    }

    @Test
    void theUavGroupAndTheExperimentKeysComeFromOneFile() throws Exception {
        Path f = Files.writeString(dir.resolve("uav.json"), "{\"uav\": {\"id\": 7, \"serialPort\": \"/dev/serial0\","
                + " \"baud\": 921600, \"broadcast\": \"10.0.0.255\", \"radioPort\": 15000, \"startNow\": true},"
                + " \"protocol\": {\"name\": \"mission\"}, \"output\": {\"folder\": \"out\"}}");
        RealUavConfig c = RealUavConfig.load(f);
        assertThat(c.resolvedUavId()).isEqualTo(7);
        assertThat(c.serialPort()).isEqualTo("/dev/serial0");
        assertThat(c.baud()).isEqualTo(921_600);
        assertThat(c.broadcastAddress().getHostAddress()).isEqualTo("10.0.0.255");
        assertThat(c.radioPort()).isEqualTo(15_000);
        assertThat(c.startNow()).isTrue();
        assertThat(c.experiment().output().folder()).isEqualTo("out");
    }

    @Test
    void badValuesAreNamedWithTheFile() throws Exception {
        Path f = Files.writeString(dir.resolve("bad.json"), "{\"uav\": {\"id\": -3, \"baud\": \"fast\"}}");
        assertThatThrownBy(() -> RealUavConfig.load(f)).isInstanceOf(ConfigException.class)
                .satisfies(e -> assertThat(((ConfigException) e).problems())
                        .anyMatch(p -> p.contains("bad.json") && p.contains("UAV id"))
                        .anyMatch(p -> p.contains("baud rate")));
    }

    @Test
    void theMacDerivedIdIsTheLastByteOfTheAddress() {
        assertThat(RealUavConfig.idFromMac(new byte[] {(byte) 0xb8, 0x27, (byte) 0xeb, 0x12, 0x34, (byte) 0xfe}))
                .isEqualTo(254);
        assertThat(RealUavConfig.defaults().withUavId("mac").uavId()).isEmpty();
    }
}
