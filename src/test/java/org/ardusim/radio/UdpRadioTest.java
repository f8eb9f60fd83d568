package org.ardusim.radio;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * Two real UDP radios on the loopback interface, sharing one port (SO_REUSEADDR) and sending to
 * the loopback broadcast address 127.255.255.255: nothing leaves the machine.
 */
@Timeout(value = 30, unit = TimeUnit.SECONDS)
class UdpRadioTest {

    private static final Duration WAIT = Duration.ofSeconds(10);

    private InetAddress broadcast;
    private int port;
    private UdpRadio a;
    private UdpRadio b;

    @BeforeEach
    void openTwoRadios() throws Exception {
        broadcast = InetAddress.getByName("127.255.255.255");
        try (DatagramSocket probe = new DatagramSocket(0, InetAddress.getLoopbackAddress())) {
            port = probe.getLocalPort();
        }
        a = new UdpRadio(UdpRadioConfig.of(1, broadcast).withPort(port));
        b = new UdpRadio(UdpRadioConfig.of(2, broadcast).withPort(port));
    }

    @AfterEach
    void closeRadios() {
        a.close();
        b.close();
    }

    private static byte[] text(String s) {
        return s.getBytes(StandardCharsets.UTF_8);
    }

    @Test
    void twoRadiosOnLoopbackExchangeFramesAndIgnoreTheirOwnBroadcasts() throws Exception {
        a.send(text("from A"));
        assertThat(b.receive(WAIT)).hasValueSatisfying(p -> assertThat(p).isEqualTo(text("from A")));
        b.send(text("from B"));
        // A's socket got its own looped-back broadcast before B's: the first thing A reads is B's frame
        assertThat(a.receive(WAIT)).hasValueSatisfying(p -> assertThat(p).isEqualTo(text("from B")));
        assertThat(a.poll()).isEmpty();
        assertThat(a.stats().sent()).isEqualTo(1);
        assertThat(a.stats().potentiallyReceived()).isEqualTo(1);
        assertThat(a.stats().delivered()).isEqualTo(1);
        assertThat(b.stats().delivered()).isEqualTo(1);
    }

    @Test
    void foreignDatagramsOnThePortAreIgnoredAndCounted() throws Exception {
        try (DatagramSocket stranger = new DatagramSocket(0, InetAddress.getLoopbackAddress())) {
            stranger.setBroadcast(true);
            byte[] junk = text("not an ArduSim frame");
            stranger.send(new DatagramPacket(junk, junk.length, broadcast, port));
            byte[] wrongVersion = {(byte) 0xA5, 0x52, 9, 0, 0, 0, 7, 1};
            stranger.send(new DatagramPacket(wrongVersion, wrongVersion.length, broadcast, port));
        }
        a.send(text("valid"));
        assertThat(b.receive(WAIT)).hasValueSatisfying(p -> assertThat(p).isEqualTo(text("valid")));
        assertThat(b.stats().foreignIgnored()).isEqualTo(2);
        assertThat(b.stats().potentiallyReceived()).isEqualTo(1);
        assertThat(b.poll()).isEmpty();
    }

    @Test
    void anEmptyPayloadIsAValidFrame() throws Exception {
        a.send(new byte[0]);
        assertThat(b.receive(WAIT)).hasValueSatisfying(p -> assertThat(p).isEmpty());
    }

    @Test
    void theLargestPayloadArrivesWholeAndALargerOneIsRefused() throws Exception {
        byte[] big = new byte[Radio.MAX_PAYLOAD_BYTES];
        for (int i = 0; i < big.length; i++) {
            big[i] = (byte) i;
        }
        a.send(big);
        assertThat(b.receive(WAIT)).hasValueSatisfying(p -> assertThat(p).isEqualTo(big));
        assertThatThrownBy(() -> a.send(new byte[Radio.MAX_PAYLOAD_BYTES + 1]))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("1473");
    }

    @Test
    void aFullReceptionQueueDropsAndCounts() throws Exception {
        try (UdpRadio small = new UdpRadio(new UdpRadioConfig(3, broadcast, port, null, Radio.MAX_PAYLOAD_BYTES))) {
            for (int i = 0; i < 3; i++) {
                a.send(new byte[1000]);
            }
            Async.awaitCondition("the three frames reach UAV 3", () -> small.stats().potentiallyReceived() == 3);
            RadioStats s = small.stats();
            assertThat(s.leftInBuffer()).isEqualTo(1);
            assertThat(s.droppedBufferFull()).isEqualTo(2);
            assertThat(small.poll()).isPresent();
            assertThat(small.poll()).isEmpty();
        }
    }

    @Test
    void receiveWithTimeoutReturnsEmptyWhenNothingArrives() throws Exception {
        assertThat(b.receive(Duration.ofMillis(50))).isEmpty();
    }

    @Test
    void closeStopsTheReceiverThreadAndReleasesABlockedReceiver() throws Exception {
        Async<byte[]> blocked = Async.start("rx", () -> b.receive());
        Async.awaitCondition("the receiver blocks", () -> threadState("rx") == Thread.State.WAITING);
        b.close();
        assertThat(blocked.failure()).isInstanceOf(RadioClosedException.class);
        assertThat(threadNamed("udp-radio-2")).isFalse();
        assertThatThrownBy(() -> b.send(text("late"))).isInstanceOf(RadioClosedException.class);
    }

    @Test
    void aMissingBroadcastAddressIsAClearConfigurationError() {
        assertThatThrownBy(() -> UdpRadioConfig.of(1, null))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("broadcast address must be configured");
    }

    @Test
    void theDefaultPortIs14650() {
        assertThat(UdpRadioConfig.of(1, broadcast).port()).isEqualTo(14650);
    }

    private static boolean threadNamed(String name) {
        return Thread.getAllStackTraces().keySet().stream().anyMatch(t -> t.getName().equals(name) && t.isAlive());
    }

    private static Thread.State threadState(String name) {
        return Thread.getAllStackTraces().keySet().stream().filter(t -> t.getName().equals(name))
                .map(Thread::getState).findFirst().orElse(Thread.State.NEW);
    }
}
