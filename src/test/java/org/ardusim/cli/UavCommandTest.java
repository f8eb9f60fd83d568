package org.ardusim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/** Bad input to the uav role: one line on standard error, a non-zero exit, nothing sent anywhere. */
@Timeout(value = 30, unit = TimeUnit.SECONDS)
class UavCommandTest {
    @TempDir
    Path dir;

    private static void assertOneLine(Captured o) {
        assertThat(o.code()).isNotZero();
        assertThat(o.err().strip()).doesNotContain("\n").doesNotContain("Exception").startsWith("ardusim uav: ");
        assertThat(o.out()).isEmpty();
    }

    @Test
    void aMissingBroadcastAddressIsOneLineSayingWhatToSet() {
        Captured o = Captured.run("uav", "--uav-id", "1", "--start-now");
        assertOneLine(o);
        assertThat(o.code()).isEqualTo(Main.EXIT_USAGE);
        assertThat(o.err()).contains("radio broadcast address missing: set --broadcast to your WiFi subnet's "
                + "broadcast address, e.g. 192.168.1.255");
    }

    @Test
    void aBroadcastAddressThatIsNotAnIpIsRefusedWithoutALookup() {
        Captured o = Captured.run("uav", "--uav-id", "1", "--broadcast", "wifi.example", "--start-now");
        assertOneLine(o);
        assertThat(o.err()).contains("'wifi.example' is not an IPv4 address");
    }

    @Test
    void aBadUavIdIsOneLine() {
        for (String bad : new String[] {"-1", "x7", "70000"}) {
            Captured o = Captured.run("uav", "--uav-id", bad, "--broadcast", "127.0.0.1", "--start-now");
            assertOneLine(o);
            assertThat(o.code()).as(bad).isEqualTo(Main.EXIT_USAGE);
            assertThat(o.err()).as(bad).contains("UAV id must be");
        }
    }

    @Test
    void aMissingSerialPortIsOneLineListingThePortsThatExist() throws Exception {
        Path mission = Files.copy(Path.of("missions/single-square.waypoints"), dir.resolve("m.waypoints"));
        Captured o = Captured.run("uav", "--uav-id", "0", "--broadcast", "127.0.0.1", "--radio-port", "14651",
                "--serial", dir.resolve("ttyMISSING").toString(), "--missions", mission.toString(),
                "--output", dir.resolve("out").toString(), "--start-now");
        assertOneLine(o);
        assertThat(o.code()).isEqualTo(RunCommand.EXIT_FAILED);
        assertThat(o.err()).contains("serial port " + dir.resolve("ttyMISSING") + " does not exist; ports found:");
        assertThat(dir.resolve("out")).doesNotExist();
    }

    @Test
    void virtualTimeIsRefusedInOneLineBeforeAnythingOpens() throws Exception {
        Path config = Files.writeString(dir.resolve("uav.json"), """
                {"simulation": {"clock": "VIRTUAL"}, "uav": {"id": "0", "broadcast": "127.0.0.1"}}
                """);
        Captured o = Captured.run("uav", "--config", config.toString(), "--start-now", "--output",
                dir.resolve("out").toString());
        assertOneLine(o);
        assertThat(o.code()).isEqualTo(Main.EXIT_USAGE);
        assertThat(o.err().strip()).isEqualTo("ardusim uav: simulation.clock VIRTUAL: a real UAV flies on the wall "
                + "clock; set simulation.clock WALL (or leave it out) in the uav's configuration");
        assertThat(dir.resolve("out")).doesNotExist();
    }

    @Test
    void aMissingMissionIsOneLine() {
        Captured o = Captured.run("uav", "--uav-id", "0", "--broadcast", "127.0.0.1",
                "--missions", dir.resolve("nope.waypoints").toString(), "--start-now");
        assertOneLine(o);
        assertThat(o.err()).contains("no such file or folder");
    }

    @Test
    void withoutStartNowItListensForTheCompanionAndWarnsAboutTheDefaultKey() throws Exception {
        int port;
        try (java.net.DatagramSocket probe = new java.net.DatagramSocket(0, java.net.InetAddress.getLoopbackAddress())) {
            port = probe.getLocalPort();
        }
        Captured o = Captured.run("uav", "--uav-id", "0", "--broadcast", "127.0.0.1", "--control-port",
                String.valueOf(port), "--serial", dir.resolve("ttyNone").toString(), "--protocol", "followme");
        assertThat(o.code()).isEqualTo(1);
        assertThat(o.err()).contains("built-in key").contains("--control-key");
        assertThat(o.err()).contains("serial port").contains("does not exist");
    }

    @Test
    void aConfigFileWithAnUnknownUavKeyIsRefused() throws Exception {
        Path cfg = Files.writeString(dir.resolve("uav.json"), "{\"uav\": {\"id\": 3, \"colour\": \"red\"}}");
        Captured o = Captured.run("uav", "--config", cfg.toString());
        assertOneLine(o);
        assertThat(o.err()).contains("unknown key uav.colour");
    }
}
