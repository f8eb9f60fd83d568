package org.ardusim.experiment.realuav;

import static org.assertj.core.api.Assertions.assertThat;

import com.google.gson.JsonParser;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.ardusim.vehicle.Fleet;
import org.ardusim.vehicle.FleetConfig;
import org.ardusim.vehicle.Home;
import org.ardusim.vehicle.VehicleSnapshot;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.condition.EnabledOnOs;
import org.junit.jupiter.api.condition.OS;
import org.junit.jupiter.api.io.TempDir;

/**
 * Three {@code uav} processes and one {@code companion}, each in its own network namespace on a private bridge
 * (made here, {@link Netns}): the radio and the control channel are real UDP broadcast between "hosts". Each UAV's
 * flight controller is an embedded vehicle of this JVM reached through its own PTY (socat), as a Pixhawk on a
 * Raspberry Pi's UART. The headless companion hears all three, sends setup once it does and start once all are
 * ready; the three fly follow-me (the lowest id is the master) and every process ends with its results.
 * Root only (namespaces); skipped otherwise, saying so.
 */
@EnabledOnOs(OS.LINUX)
@Timeout(value = 6, unit = TimeUnit.MINUTES)
class NetnsSwarmTest {
    private static final double LAT = 39.482;
    private static final double LON = -0.346;
    private static final int[] IDS = {21, 22, 23};

    @TempDir
    Path dir;

    @Test
    void threeUavProcessesAndACompanionFlyFollowMeOverUdpBroadcastBetweenNamespaces() throws Exception {
        Netns.requireRoot();
        PtyBridge.requireSocat();
        int n = IDS.length;
        double metrePerDegLon = 111_320 * Math.cos(Math.toRadians(LAT));
        List<Home> homes = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            homes.add(new Home(LAT, LON + 10.0 * i / metrePerDegLon, 0, 0));
        }
        FleetConfig fc = FleetConfig.of(n).withBasePort(0).withGpsLockDelayS(0).withHomes(homes);
        List<Process> processes = new ArrayList<>();
        List<PtyBridge> ptys = new ArrayList<>();
        List<double[]> track = new ArrayList<>();   // per sample: east, north, alt of each vehicle
        try (Fleet fleet = Fleet.start(fc); Netns net = new Netns()) {
            for (int i = 0; i < n; i++) {
                ptys.add(PtyBridge.toTcp(dir, "ttyUAV" + i, fleet.port(i)));
            }
            List<Process> uavs = new ArrayList<>();
            for (int i = 0; i < n; i++) {
                String ns = net.addHost(i);
                Path config = Files.writeString(dir.resolve("uav" + i + ".json"), "{\"uav\": {\"id\": " + IDS[i]
                        + ", \"serialPort\": \"" + ptys.get(i).path() + "\", \"broadcast\": \"" + Netns.BROADCAST
                        + "\", \"controlKey\": \"netns test\"}, \"protocol\": {\"name\": \"followme\", \"options\": "
                        + "{\"squareM\": 30, \"speedMps\": 4}}, \"output\": {\"folder\": \"" + dir.resolve("out" + i)
                        + "\"}, \"simulation\": {\"timeLimitS\": 240}}");
                Process p = start(ns, "uav" + i, List.of("uav", "--config", config.toString()));
                uavs.add(p);
                processes.add(p);
            }
            String companionNs = net.addHost(n);
            Process companion = start(companionNs, "companion", List.of("companion", "--headless", "--broadcast",
                    Netns.BROADCAST, "--key", "netns test", "--setup-when", String.valueOf(n), "--start-after-setup",
                    "--exit-when-ended", "--yes"));
            processes.add(companion);

            long deadline = System.nanoTime() + TimeUnit.MINUTES.toNanos(5);
            while (processes.stream().anyMatch(Process::isAlive) && System.nanoTime() < deadline) {
                double[] row = new double[3 * n];
                for (int i = 0; i < n; i++) {
                    VehicleSnapshot s = fleet.snapshot(i);
                    row[3 * i] = (s.lonDeg() - LON) * metrePerDegLon;
                    row[3 * i + 1] = (s.latDeg() - LAT) * 111_320;
                    row[3 * i + 2] = s.altRelM();
                }
                track.add(row);
                processes.get(processes.size() - 1).waitFor(200, TimeUnit.MILLISECONDS);
            }
            for (int i = 0; i < n; i++) {
                Process p = uavs.get(i);
                assertThat(p.waitFor(1, TimeUnit.SECONDS)).as("uav %d ended; log:%n%s", i, log("uav" + i)).isTrue();
                assertThat(p.exitValue()).as("uav %d exit code; log:%n%s", i, log("uav" + i)).isZero();
                assertThat(fleet.snapshot(i).armed()).as("UAV %d landed and disarmed", IDS[i]).isFalse();
            }
            assertThat(companion.waitFor(20, TimeUnit.SECONDS)).as("companion ended; log:%n%s", log("companion"))
                    .isTrue();
            String companionOut = log("companion");
            assertThat(companion.exitValue()).as("companion exit code; log:%n%s", companionOut).isZero();
            for (int id : IDS) {
                assertThat(companionOut).as("the companion heard UAV %d", id).contains("UAV " + id);
            }
            assertThat(companionOut).contains("SETUP: acknowledged by 3 of 3").contains("START: acknowledged by 3 of 3");
        } finally {
            for (Process p : processes) {
                p.descendants().forEach(ProcessHandle::destroyForcibly);
                p.destroyForcibly();
            }
            for (PtyBridge b : ptys) {
                b.close();
            }
        }
        for (int i = 0; i < n; i++) {
            Path folder = Path.of(Files.readString(dir.resolve("uav" + i + ".out")).strip());
            assertThat(folder).as("results folder of UAV %d", IDS[i]).isDirectory();
            var summary = JsonParser.parseString(Files.readString(folder.resolve("summary.json"))).getAsJsonObject();
            assertThat(summary.get("outcome").getAsString()).as("UAV %d outcome", IDS[i]).isEqualTo("COMPLETED");
            assertThat(Files.exists(folder.resolve("path_" + IDS[i] + ".csv"))).isTrue();
            if (i > 0) {
                assertFollowed(IDS[i], folder.resolve("formation.csv"));
            }
        }
        assertFlewFollowMe(track, n);
    }

    /** A follower's own record of its distance to its slot while the master flew its route. */
    private static void assertFollowed(int id, Path csv) throws IOException {
        List<String> lines = Files.readAllLines(csv);
        assertThat(lines.get(0)).isEqualTo("uav,time_s,error_m,master_moving");
        double sum = 0;
        double max = 0;
        int count = 0;
        for (String line : lines.subList(1, lines.size())) {
            String[] f = line.split(",");
            if (Boolean.parseBoolean(f[3]) || "1".equals(f[3])) {
                double e = Double.parseDouble(f[2]);
                sum += e;
                max = Math.max(max, e);
                count++;
            }
        }
        System.out.printf(java.util.Locale.ROOT, "follower %d: formation error while the master flew: mean %.2f m, "
                + "max %.2f m over %d samples%n", id, sum / count, max, count);
        assertThat(count).as("follower %d followed the moving master", id).isGreaterThan(50);
        assertThat(sum / count).as("follower %d's mean distance to its slot", id).isLessThan(10);
    }

    /** All flew; the master covered its square; each follower stayed near the master while it flew. */
    private static void assertFlewFollowMe(List<double[]> track, int n) {
        double[] maxAlt = new double[n];
        double masterPath = 0;
        double worstFollowerGap = 0;
        for (int k = 0; k < track.size(); k++) {
            double[] r = track.get(k);
            for (int i = 0; i < n; i++) {
                maxAlt[i] = Math.max(maxAlt[i], r[3 * i + 2]);
            }
            if (k > 0) {
                double[] q = track.get(k - 1);
                masterPath += Math.hypot(r[0] - q[0], r[1] - q[1]);
            }
            if (r[2] > 8) {   // the master is at altitude: the followers fly around it
                for (int i = 1; i < n; i++) {
                    if (r[3 * i + 2] > 8) {
                        worstFollowerGap = Math.max(worstFollowerGap,
                                Math.hypot(r[3 * i] - r[0], r[3 * i + 1] - r[1]));
                    }
                }
            }
        }
        for (int i = 0; i < n; i++) {
            assertThat(maxAlt[i]).as("UAV %d climbed", IDS[i]).isGreaterThan(8);
        }
        assertThat(masterPath).as("the master flew its 30 m square").isGreaterThan(100);
        assertThat(worstFollowerGap).as("followers stayed in formation (slots 10 and 20 m from the master)")
                .isLessThan(35);
    }

    private Process start(String ns, String name, List<String> args) throws IOException {
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        List<String> command = new ArrayList<>(List.of(java, "-XX:+UseSerialGC", "-XX:TieredStopAtLevel=1",
                "-Djava.awt.headless=true", "-cp", System.getProperty("java.class.path"), "org.ardusim.cli.Main"));
        command.addAll(args);
        return new ProcessBuilder(Netns.inside(ns, command))
                .redirectOutput(dir.resolve(name + ".out").toFile())
                .redirectError(dir.resolve(name + ".err").toFile())
                .start();
    }

    private String log(String name) {
        StringBuilder b = new StringBuilder();
        for (String ext : List.of(".out", ".err")) {
            try {
                b.append(Files.readString(dir.resolve(name + ext), StandardCharsets.UTF_8));
            } catch (IOException e) {
                b.append("(no ").append(name).append(ext).append(")");
            }
        }
        return b.toString();
    }
}
