package org.ardusim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.InputStream;
import java.io.PipedInputStream;
import java.io.PipedOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import org.ardusim.experiment.Emergency;
import org.ardusim.experiment.Swarm;
import org.ardusim.experiment.remote.ControlConfig;
import org.ardusim.gui.LoopbackUav;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/**
 * The companion role on the command line: its usage errors, and the headless console against real UAV control
 * endpoints on the loopback broadcast address (a free port per test).
 */
class CompanionCommandTest {
    private static final Duration WAIT = Duration.ofSeconds(20);
    private static final String KEY = "companion tests";
    private final List<LoopbackUav> uavs = new ArrayList<>();

    @AfterEach
    void closeUavs() throws InterruptedException {
        for (LoopbackUav u : uavs) {
            u.close();
        }
    }

    private record Outcome(int code, String out, String err) {
    }

    /** Runs the role synchronously with {@code in} as its console input, capturing both outputs. */
    private static synchronized Outcome run(InputStream in, String... args) {
        PrintStream oldErr = System.err;
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        try {
            System.setErr(new PrintStream(err, true, StandardCharsets.UTF_8));
            int code = Main.execute(factory(in, new PrintStream(out, true, StandardCharsets.UTF_8)), args);
            return new Outcome(code, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
        } finally {
            System.setErr(oldErr);
        }
    }

    private static CommandLine.IFactory factory(InputStream in, PrintStream out) {
        return new CommandLine.IFactory() {
            @Override
            public <K> K create(Class<K> cls) throws Exception {
                if (cls == CompanionCommand.class) {
                    return cls.cast(new CompanionCommand(in, out));
                }
                return CommandLine.defaultFactory().create(cls);
            }
        };
    }

    private static InputStream noInput() {
        return new ByteArrayInputStream(new byte[0]);
    }

    @Test
    void aMissingBroadcastAddressIsOneLineAndExitTwo() {
        Outcome o = run(noInput(), "companion", "--headless");
        assertThat(o.code()).isEqualTo(Main.EXIT_USAGE);
        assertThat(o.err().lines().toList()).containsExactly("ardusim companion: control broadcast address missing: "
                + "set --broadcast to your WiFi subnet's broadcast address, e.g. 192.168.1.255");
    }

    @Test
    void aBroadcastAddressThatIsNoIpv4LiteralIsAUsageError() {
        for (String bad : List.of("localhost", "300.1.1.255", "192.168.1", "::1")) {
            Outcome o = run(noInput(), "companion", "--headless", "--broadcast", bad);
            assertThat(o.code()).as(bad).isEqualTo(Main.EXIT_USAGE);
            assertThat(o.err().lines().toList()).as(bad).hasSize(1);
            assertThat(o.err()).as(bad).contains("--broadcast must be an IPv4 address");
        }
    }

    @Test
    void keyAndKeyFileTogetherAreAUsageError(@TempDir Path dir) throws Exception {
        Path file = Files.writeString(dir.resolve("key"), "secret\n");
        Outcome o = run(noInput(), "companion", "--headless", "--broadcast", "127.255.255.255", "--key", "a",
                "--key-file", file.toString());
        assertThat(o.code()).isEqualTo(Main.EXIT_USAGE);
        assertThat(o.err().lines().toList()).hasSize(1);
        assertThat(o.err()).contains("--key and --key-file are mutually exclusive");
    }

    @Test
    void theDefaultKeyIsWarnedAboutOnceAndTheEndOfTheInputEndsTheConsole() {
        int port = LoopbackUav.freeUdpPort();
        Outcome o = run(noInput(), "companion", "--headless", "--broadcast", "127.255.255.255", "--port",
                String.valueOf(port));
        assertThat(o.code()).isZero();
        assertThat(o.err().lines().filter(l -> l.contains("warning")).toList()).singleElement().asString()
                .contains("any ArduSim companion on the network can command");
        assertThat(o.out()).contains("listening on port " + port);
    }

    @Test
    void anEmptyKeyFileIsAUsageError(@TempDir Path dir) throws Exception {
        Path file = Files.writeString(dir.resolve("key"), "\n");
        Outcome o = run(noInput(), "companion", "--headless", "--broadcast", "127.255.255.255", "--key-file",
                file.toString());
        assertThat(o.code()).isEqualTo(Main.EXIT_USAGE);
        assertThat(o.err()).contains("first line (the passphrase) is empty");
    }

    // ---- the console against real endpoints ---------------------------------------------------------------

    private ControlConfig withUavs(int... ids) {
        ControlConfig config = LoopbackUav.loopbackConfig();
        for (int i = 0; i < ids.length; i++) {
            uavs.add(new LoopbackUav(ids[i], config, 39.4826 + i * 1e-4, -0.3462 + i * 1e-4));
        }
        return config;
    }

    private LoopbackUav uav(int id) {
        return uavs.stream().filter(u -> u.id() == id).findFirst().orElseThrow();
    }

    private static String[] args(ControlConfig c, String... more) {
        List<String> a = new ArrayList<>(List.of("companion", "--headless", "--broadcast", "127.255.255.255",
                "--port", String.valueOf(c.port()), "--key", KEY));
        a.addAll(List.of(more));
        return a.toArray(String[]::new);
    }

    /** A console running on its own thread, fed line by line. */
    private static final class Console {
        final PipedOutputStream typed = new PipedOutputStream();
        final ByteArrayOutputStream printed = new ByteArrayOutputStream();
        final CompletableFuture<Integer> exit = new CompletableFuture<>();
        final Thread thread;

        Console(String... args) throws Exception {
            PipedInputStream in = new PipedInputStream(typed);
            PrintStream out = new PrintStream(printed, true, StandardCharsets.UTF_8);
            thread = new Thread(() -> {
                try {
                    exit.complete(Main.execute(factory(in, out), args));
                } catch (Throwable t) {
                    exit.completeExceptionally(t);
                }
            }, "test-companion-console");
            thread.start();
        }

        void type(String line) throws Exception {
            typed.write((line + "\n").getBytes(StandardCharsets.UTF_8));
            typed.flush();
        }

        String output() {
            return printed.toString(StandardCharsets.UTF_8);
        }

        void awaitOutput(String text) {
            LoopbackUav.await("the console printing '" + text + "' (printed so far:\n" + output() + ")", WAIT,
                    () -> output().contains(text));
        }

        int quit() throws Exception {
            type("quit");
            int code = exit.get(WAIT.toSeconds(), TimeUnit.SECONDS);
            thread.join(WAIT.toMillis());
            typed.close();
            return code;
        }
    }

    @Test
    @Timeout(90)
    void setupWhenThreeAndStartAfterSetupRunTheSwarmThroughItsTestAndExitWhenItEnded() throws Exception {
        ControlConfig c = withUavs(3, 7, 12);
        Console console = new Console(args(c, "--setup-when", "3", "--start-after-setup", "--exit-when-ended"));
        for (LoopbackUav u : uavs) {
            Swarm s = u.swarm().get(WAIT.toSeconds(), TimeUnit.SECONDS);
            assertThat(s.members()).extracting(Swarm.Member::id).containsExactly(3, 7, 12);
        }
        for (LoopbackUav u : uavs) {
            u.started().get(WAIT.toSeconds(), TimeUnit.SECONDS);
        }
        console.awaitOutput("START: acknowledged by 3 of 3");
        assertThat(console.output()).contains("SETUP: acknowledged by 3 of 3");
        uavs.forEach(u -> u.setState("ENDED"));
        assertThat(console.exit.get(WAIT.toSeconds(), TimeUnit.SECONDS)).isZero();
        assertThat(console.output()).contains("UAV 7 heard from ").contains("UAV 7: READY_TO_START -> ")
                .contains("--exit-when-ended: all 3 UAVs ENDED");
        console.typed.close();
    }

    @Test
    @Timeout(60)
    void landSevenConfirmedReachesOnlySeven() throws Exception {
        ControlConfig c = withUavs(3, 7);
        Console console = new Console(args(c));
        console.awaitOutput("UAV 3 heard from ");
        console.awaitOutput("UAV 7 heard from ");
        console.type("land 7");
        console.awaitOutput("Land UAV 7? [yes/N]");
        console.type("yes");
        LoopbackUav.await("UAV 7 told to land", WAIT, () -> uav(7).emergencies().equals(List.of(Emergency.LAND)));
        console.awaitOutput("LAND: acknowledged by 1 of 1");
        console.type("list");
        console.awaitOutput("EMERGENCY");
        assertThat(console.quit()).isZero();
        assertThat(uav(3).emergencies()).isEmpty();
        assertThat(uav(7).emergencies()).containsExactly(Emergency.LAND);
    }

    @Test
    @Timeout(60)
    void landSevenAnsweredNoReachesNone() throws Exception {
        ControlConfig c = withUavs(3, 7);
        Console console = new Console(args(c));
        console.awaitOutput("UAV 7 heard from ");
        console.awaitOutput("UAV 3 heard from ");
        console.type("land 7");
        console.awaitOutput("Land UAV 7? [yes/N]");
        console.type("no");
        console.awaitOutput("LAND: not sent");
        console.type("list");
        console.awaitOutput("WAITING_SETUP");
        assertThat(console.quit()).isZero();
        assertThat(uav(3).emergencies()).isEmpty();
        assertThat(uav(7).emergencies()).isEmpty();
        assertThat(console.output()).doesNotContain("LAND: acknowledged");
    }

    @Test
    @Timeout(60)
    void anUnknownCommandPrintsTheHelpLineAndTheConsoleCarriesOn() throws Exception {
        ControlConfig c = withUavs(3);
        Console console = new Console(args(c));
        console.awaitOutput("UAV 3 heard from ");
        console.type("fly away");
        console.awaitOutput("unknown command 'fly away'; " + CompanionConsole.HELP);
        console.type("land 9");
        console.awaitOutput("land: not sent: UAV 9 is not heard");
        console.type("start");
        console.awaitOutput("start: not sent: not every UAV is READY_TO_START: UAV 3 is WAITING_SETUP");
        assertThat(console.quit()).isZero();
        assertThat(uav(3).emergencies()).isEmpty();
    }

    @Test
    @Timeout(60)
    void recoverAllWithYesReachesEveryUavWithoutAsking() throws Exception {
        ControlConfig c = withUavs(3, 7);
        Console console = new Console(args(c, "--yes"));
        console.awaitOutput("UAV 3 heard from ");
        console.awaitOutput("UAV 7 heard from ");
        console.type("recover all");
        LoopbackUav.await("both told to give control back", WAIT, () -> uavs.stream()
                .allMatch(u -> u.emergencies().equals(List.of(Emergency.RECOVER_CONTROL))));
        console.awaitOutput("RECOVER CONTROL: acknowledged by 2 of 2");
        assertThat(console.output()).doesNotContain("[yes/N]");
        assertThat(console.quit()).isZero();
    }

    @Test
    @Timeout(60)
    void withoutHeadlessTheWindowOpensAndClosingItEndsTheRole() throws Exception {
        org.junit.jupiter.api.Assumptions.assumeTrue(Main.displayAvailable(),
                "needs a display (run under xvfb-run)");
        System.setProperty("ardusim.tiles", "off");
        ControlConfig c = withUavs(3);
        Console role = new Console("companion", "--broadcast", "127.255.255.255", "--port",
                String.valueOf(c.port()), "--key", KEY);
        org.ardusim.gui.CompanionWindow w = org.ardusim.gui.Edt.awaitWindow("the companion window", WAIT,
                org.ardusim.gui.CompanionWindow.class);
        assertThat(org.ardusim.gui.Edt.call(w::getTitle)).isEqualTo("ArduSim companion — 127.255.255.255:"
                + c.port());
        org.ardusim.gui.Edt.await("UAV 3 in the table", WAIT, () -> w.model().getRowCount() == 1);
        org.ardusim.gui.Edt.run(w::dispose);
        assertThat(role.exit.get(WAIT.toSeconds(), TimeUnit.SECONDS)).isZero();
        role.typed.close();
    }

    @Test
    void theScriptingOptionsNeedHeadless() {
        Outcome o = run(noInput(), "companion", "--broadcast", "127.255.255.255", "--setup-when", "2");
        assertThat(o.code()).isEqualTo(Main.EXIT_USAGE);
        assertThat(o.err().lines().toList()).hasSize(1);
    }
}
