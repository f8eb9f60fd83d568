package org.ardusim.sitl;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.ardusim.testing.Sigint;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/** Process handling with fake executables (python3 scripts that only open the port, or crash). */
@Timeout(value = 60, unit = TimeUnit.SECONDS)
class SitlLauncherTest {
    @TempDir
    Path tmp;

    SitlOptions options(Path bin, int n) {
        return SitlOptions.of(bin, n).withBasePort(FakeSitl.freeBase(n)).withDefaults(List.of())
                .withDirs(tmp.resolve("work"), tmp.resolve("logs")).withParallelism(2, Duration.ofSeconds(20));
    }

    @Test
    void startsEveryInstanceListeningThenKillsThemAndDeletesTheirDirectories() throws Exception {
        Files.createDirectories(tmp.resolve("work"));
        Path bin = FakeSitl.write(tmp, "fake-ok");
        SitlOptions o = options(bin, 3).withWind(5, 90).withOverrides(Map.of("WPNAV_SPEED", 700.0));
        List<ProcessHandle> procs = new ArrayList<>();
        Path root;
        try (SitlLauncher l = SitlLauncher.start(o)) {
            root = l.root();
            assertThat(root).startsWith(tmp.resolve("work"));
            assertThat(l.instances()).hasSize(3);
            for (SitlInstance s : l.instances()) {
                assertThat(s.isAlive()).isTrue();
                assertThat(s.port()).isEqualTo(o.basePort() + 10 * s.index());
                try (Socket sock = new Socket(InetAddress.getLoopbackAddress(), s.port())) {
                    assertThat(sock.isConnected()).isTrue();
                }
                String parm = Files.readString(s.workDir().resolve("ardusim-uav" + s.index() + ".parm"));
                assertThat(parm).contains("SIM_WIND_SPD     5", "SIM_WIND_DIR     90", "WPNAV_SPEED      700",
                        "LOG_BACKEND_TYPE 0");
                procs.add(ProcessHandle.of(s.pid()).orElseThrow());
            }
        }
        for (ProcessHandle p : procs) {
            assertThat(p.onExit().get(10, TimeUnit.SECONDS).isAlive()).isFalse();
        }
        assertThat(root).doesNotExist();
        assertThat(tmp.resolve("logs").resolve("sitl-1.log")).content().contains("Waiting for connection",
                "--sysid 2", "-I 1");
    }

    @Test
    void aCrashingBinaryFailsWithItsOutputAndLeavesNothingBehind() throws Exception {
        Files.createDirectories(tmp.resolve("work"));
        Path bin = FakeSitl.write(tmp, "fake-crash");
        assertThatThrownBy(() -> SitlLauncher.start(options(bin, 2)))
                .isInstanceOf(SitlException.class)
                .hasMessageContaining("arducopter exited with code 3")
                .hasMessageContaining("Segmentation fault (fake)");
        try (var s = Files.list(tmp.resolve("work"))) {
            assertThat(s).isEmpty();
        }
    }

    @Test
    void aBinaryThatNeverListensTimesOutAndIsKilled() throws Exception {
        Files.createDirectories(tmp.resolve("work"));
        Path bin = FakeSitl.write(tmp, "fake-silent");
        SitlOptions o = options(bin, 1).withParallelism(1, Duration.ofMillis(1500));
        assertThatThrownBy(() -> SitlLauncher.start(o)).isInstanceOf(SitlException.class)
                .hasMessageContaining("did not listen on port " + o.basePort());
        try (var s = Files.list(tmp.resolve("work"))) {
            assertThat(s).isEmpty();
        }
        // the port is free again: the process is gone
        try (ServerSocket s = new ServerSocket(o.basePort(), 1, InetAddress.getLoopbackAddress())) {
            assertThat(s.isBound()).isTrue();
        }
    }

    @Test
    void aPortInUseIsReportedBeforeAnythingStarts() throws Exception {
        Path bin = FakeSitl.write(tmp, "fake-ok");
        SitlOptions o = options(bin, 2);
        try (ServerSocket busy = new ServerSocket(o.basePort() + 10, 1, InetAddress.getLoopbackAddress())) {
            assertThat(busy.isBound()).isTrue();
            assertThatThrownBy(() -> SitlLauncher.start(o)).isInstanceOf(SitlException.class)
                    .hasMessageContaining("TCP port " + (o.basePort() + 10))
                    .hasMessageContaining("UAV 1")
                    .hasMessageContaining("already in use");
        }
    }

    @Test
    void ctrlCOnTheJvmKillsEveryChildAndDeletesTheTempRoot() throws Exception {
        Path bin = FakeSitl.write(tmp, "fake-ok");
        int base = FakeSitl.freeBase(2);
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        Process jvm = new ProcessBuilder(Sigint.receivable(List.of(java, "-cp", System.getProperty("java.class.path"),
                SitlChildMain.class.getName(), bin.toString(), Integer.toString(base)))).redirectErrorStream(true)
                .start();
        try {
            BufferedReader out = new BufferedReader(new InputStreamReader(jvm.getInputStream(), StandardCharsets.UTF_8));
            List<Long> pids = new ArrayList<>();
            Path root = null;
            String line;
            while ((line = out.readLine()) != null) {
                if (line.startsWith("ROOT ")) {
                    root = Path.of(line.substring(5));
                } else if (line.startsWith("PIDS")) {
                    for (String p : line.substring(4).trim().split(" ")) {
                        pids.add(Long.parseLong(p));
                    }
                    break;
                }
            }
            assertThat(pids).as("child printed the SITL pids").hasSize(2);
            assertThat(root).exists();
            Process kill = new ProcessBuilder("kill", "-INT", Long.toString(jvm.pid())).inheritIO().start();
            assertThat(kill.waitFor(10, TimeUnit.SECONDS)).isTrue();
            assertThat(jvm.waitFor(30, TimeUnit.SECONDS)).as("child JVM exits on SIGINT").isTrue();
            for (long pid : pids) {
                ProcessHandle h = ProcessHandle.of(pid).orElse(null);
                if (h != null) {
                    assertThat(h.onExit().get(10, TimeUnit.SECONDS).isAlive()).isFalse();
                }
            }
            assertThat(root).doesNotExist();
        } finally {
            jvm.descendants().forEach(ProcessHandle::destroyForcibly);   // when the test failed before its cleanup
            jvm.destroyForcibly();
        }
    }
}
