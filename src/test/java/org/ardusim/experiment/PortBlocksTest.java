package org.ardusim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.InetAddress;
import java.net.ServerSocket;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.CyclicBarrier;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import org.ardusim.experiment.PortBlocks.Choice;
import org.ardusim.experiment.PortBlocks.Kind;
import org.ardusim.experiment.PortBlocks.Layout;
import org.ardusim.experiment.PortBlocks.Port;
import org.junit.jupiter.api.Test;

/** The search rule for the vehicles' ports, on a made-up set of busy ports (and once on a real socket). */
class PortBlocksTest {

    private static PortBlocks.Probe busy(Port... ports) {
        Set<Port> taken = Set.of(ports);
        return p -> !taken.contains(p);
    }

    private static Port tcp(int n) {
        return new Port(Kind.TCP, n);
    }

    @Test
    void aFreeBlockIsTakenWhereItIsAndSaysNothing() {
        // 5860 is just past the block of ten, 5760..5850
        Choice c = PortBlocks.firstFreeBlock(5760, 10, Layout.EMBEDDED, busy(tcp(5860))).orElseThrow();
        assertThat(c.basePort()).isEqualTo(5760);
        assertThat(c.moved()).isFalse();
        assertThat(c.notice()).isEmpty();
    }

    @Test
    void oneBusyPortMovesTheWholeFleetToTheNextBlockAndNamesThatPort() {
        Choice c = PortBlocks.firstFreeBlock(5760, 4, Layout.EMBEDDED, busy(tcp(5770))).orElseThrow();
        assertThat(c.basePort()).as("the next block of 4·10 ports").isEqualTo(5800);
        assertThat(c.notice()).contains("port 5770 busy: vehicles on 5800, 5810, …, 5830");
    }

    @Test
    void busyBlocksAreSteppedOverUntilAFreeOne() {
        Choice c = PortBlocks.firstFreeBlock(5760, 2, Layout.EMBEDDED, busy(tcp(5760), tcp(5790), tcp(5800)))
                .orElseThrow();
        assertThat(c.basePort()).isEqualTo(5820);
        assertThat(c.notice()).as("the first busy port of the first choice").contains(
                "port 5760 busy: vehicles on 5820, 5830");
    }

    @Test
    void aSitlBlockIsBusyWhenASerialPortOrItsUdpRcInputIsTaken() {
        assertThat(Layout.SITL.of(6000, 2)).containsExactly(tcp(6020), tcp(6022), tcp(6023),
                new Port(Kind.UDP, 6025));
        assertThat(Layout.SITL.of(5760, 1)).as("SITL's own base: its own RC port 5501 + 10·i")
                .contains(new Port(Kind.UDP, 5511));
        Choice udp = PortBlocks.firstFreeBlock(6000, 3, Layout.SITL, busy(new Port(Kind.UDP, 6015))).orElseThrow();
        assertThat(udp.basePort()).isEqualTo(6030);
        assertThat(udp.notice()).contains("port 6015 busy: vehicles on 6030, 6040, 6050");
        Choice serial2 = PortBlocks.firstFreeBlock(6000, 1, Layout.SITL, busy(tcp(6003))).orElseThrow();
        assertThat(serial2.basePort()).isEqualTo(6010);
        assertThat(serial2.notice()).contains("port 6003 busy: vehicle on 6010");
    }

    @Test
    void noBlockBelowPort65536IsNoChoice() {
        assertThat(PortBlocks.firstFreeBlock(65530, 1, Layout.EMBEDDED, busy(tcp(65530)))).isEmpty();
        assertThat(PortBlocks.firstFreeBlock(65530, 1, Layout.SITL, busy())).as("65530 + 5 fits, 65540 does not")
                .isPresent();
        assertThat(PortBlocks.fits(65531, 1, Layout.SITL)).isFalse();
        assertThat(PortBlocks.nextBase(65000, 50, Layout.EMBEDDED)).isEmpty();
        assertThat(PortBlocks.nextBase(5760, 10, Layout.EMBEDDED)).hasValue(5860);
    }

    @Test
    void theLoopbackProbeSeesAListeningSocket() throws Exception {
        try (ServerSocket held = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            int p = held.getLocalPort();
            assertThat(PortBlocks.LOOPBACK.free(tcp(p))).isFalse();
            assertThat(PortBlocks.firstBusy(p, 1, Layout.EMBEDDED, PortBlocks.LOOPBACK)).isEqualTo(Optional.of(tcp(p)));
        }
    }

    @Test
    void theNoticeListsUpToThreeVehiclesWhole() {
        assertThat(PortBlocks.portsText(5800, 1)).isEqualTo("5800");
        assertThat(PortBlocks.portsText(5800, 3)).isEqualTo("5800, 5810, 5820");
        assertThat(PortBlocks.portsText(5800, 10)).isEqualTo("5800, 5810, …, 5890");
    }

    @Test
    void runsClaimingAtOnceGetDisjointBlocksAndAClosedClaimFreesItsBlock() throws Exception {
        // a probe that finds every port free (as two runs of one JVM do before either has bound): only the claims
        // keep them apart; a range of its own (no real socket is bound here)
        int threads = 8;
        CyclicBarrier together = new CyclicBarrier(threads);
        ExecutorService pool = Executors.newFixedThreadPool(threads);
        List<PortBlocks.Claim> claims = new ArrayList<>();
        try {
            List<Future<PortBlocks.Claim>> fs = new ArrayList<>();
            for (int i = 0; i < threads; i++) {
                fs.add(pool.submit(() -> {
                    together.await(10, TimeUnit.SECONDS);
                    return PortBlocks.claimFirstFreeBlock(41000, 3, Layout.EMBEDDED, busy()).orElseThrow();
                }));
            }
            for (Future<PortBlocks.Claim> f : fs) {
                claims.add(f.get(10, TimeUnit.SECONDS));
            }
            assertThat(claims.stream().map(c -> c.choice().basePort()))
                    .as("eight blocks of 3·10 ports side by side, none twice")
                    .containsExactlyInAnyOrder(41000, 41030, 41060, 41090, 41120, 41150, 41180, 41210);
            PortBlocks.Claim first = claims.stream().filter(c -> c.choice().basePort() == 41000).findFirst()
                    .orElseThrow();
            assertThat(first.choice().moved()).isFalse();
            assertThat(claims).filteredOn(c -> c != first).allMatch(c -> c.choice().moved());
            first.close();
            try (PortBlocks.Claim again = PortBlocks.claimFirstFreeBlock(41000, 3, Layout.EMBEDDED, busy())
                    .orElseThrow()) {
                assertThat(again.choice().basePort()).as("given back: free again").isEqualTo(41000);
            }
            try (PortBlocks.Claim sitl = PortBlocks.claimFirstFreeBlock(40990, 1, Layout.SITL, busy()).orElseThrow();
                    PortBlocks.Claim embedded = PortBlocks.claimFirstFreeBlock(40995, 1, Layout.EMBEDDED, busy())
                            .orElseThrow()) {
                assertThat(sitl.choice().basePort()).isEqualTo(40990);
                assertThat(embedded.choice().basePort()).as("40995 is the claimed SITL block's UDP RC input")
                        .isEqualTo(41005);
            }
        } finally {
            claims.forEach(PortBlocks.Claim::close);
            pool.shutdownNow();
        }
    }
}
