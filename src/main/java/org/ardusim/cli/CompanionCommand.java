package org.ardusim.cli;

import java.io.IOException;
import java.io.InputStream;
import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.net.InetAddress;
import java.net.UnknownHostException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutionException;
import java.util.regex.Pattern;
import org.ardusim.experiment.remote.CompanionStation;
import org.ardusim.experiment.remote.ControlConfig;
import org.ardusim.experiment.remote.ControlKey;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * The {@code companion} role: the laptop's end of the control channel. Hears the real UAVs' status beacons on
 * the control port, sends them setup, start and emergency commands, in a window (the simulator's map and a
 * table) or, with {@code --headless}, on the console. Exit codes: 0 done, 1 the port could not be opened (or
 * {@code --exit-when-ended} saw a UAV fall silent), 2 a usage error, 130 interrupted.
 */
@Command(name = "companion", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = "PC companion for real UAVs: list them, send setup and start, emergency actions.",
        footer = {"", "Examples:",
            "  ardusim companion --broadcast 192.168.1.255 --key-file ~/.ardusim-key",
            "  ardusim companion --broadcast 192.168.1.255 --headless",
            "  ardusim companion --broadcast 192.168.1.255 --headless --setup-when 3 \\",
            "      --start-after-setup --exit-when-ended < /dev/null",
            "", "See docs/companion.md."})
final class CompanionCommand implements Callable<Integer> {
    private static final String NAME = "ardusim companion: ";
    private static final Pattern IPV4 = Pattern.compile("(\\d{1,3})\\.(\\d{1,3})\\.(\\d{1,3})\\.(\\d{1,3})");

    @Option(names = "--broadcast", paramLabel = "ADDR", description = "Broadcast address of the WiFi subnet the "
            + "UAVs are on, an IPv4 literal, e.g. 192.168.1.255 (no default; the UAVs' uav.broadcast).")
    String broadcast;

    @Option(names = "--port", paramLabel = "P", defaultValue = "14651",
            description = "UDP port of the control channel, the same as the UAVs' (default: ${DEFAULT-VALUE}).")
    int port = ControlConfig.DEFAULT_PORT;

    @Option(names = "--key", paramLabel = "PASSPHRASE", description = "Passphrase shared with the UAVs "
            + "(their uav.controlKey / --control-key); default: the built-in key, with a warning.")
    String key;

    @Option(names = "--key-file", paramLabel = "FILE", description = "Read the passphrase from the first line of "
            + "FILE instead (not with --key).")
    Path keyFile;

    @Option(names = "--bind", paramLabel = "ADDR", description = "Local IPv4 address to listen on "
            + "(default: every interface, which receiving broadcasts needs on Linux).")
    String bind;

    @Option(names = "--headless", description = "No window: a console reading commands from standard input.")
    boolean headless;

    @Option(names = "--setup-when", paramLabel = "N", description = "Headless: send SETUP to all once N UAVs are "
            + "heard and all of them are WAITING_SETUP.")
    Integer setupWhen;

    @Option(names = "--start-after-setup", description = "Headless: send START once every UAV of the swarm SETUP "
            + "named is READY_TO_START.")
    boolean startAfterSetup;

    @Option(names = "--exit-when-ended", description = "Headless: exit once every swarm member is ENDED (exit 0) "
            + "or silent for 15 s after START (exit 1).")
    boolean exitWhenEnded;

    @Option(names = "--yes", description = "Headless: do not ask before emergency actions.")
    boolean yes;

    private final InputStream in;
    private final PrintStream out;

    CompanionCommand() {
        this(System.in, System.out);
    }

    /** With another input and output for the console (tests). */
    CompanionCommand(InputStream in, PrintStream out) {
        this.in = in;
        this.out = out;
    }

    @Override
    public Integer call() {
        PrintStream err = System.err;
        ControlConfig config;
        try {
            config = config();
        } catch (IllegalArgumentException e) {
            err.println(NAME + e.getMessage());
            return Main.EXIT_USAGE;
        }
        if (!headless && !Main.displayAvailable()) {
            err.println(NAME + "no display found; use --headless for the console companion");
            return Main.EXIT_USAGE;
        }
        if (!headless && (setupWhen != null || startAfterSetup || exitWhenEnded || yes)) {
            err.println(NAME + "--setup-when, --start-after-setup, --exit-when-ended and --yes need --headless");
            return Main.EXIT_USAGE;
        }
        if (config.key().isDefault()) {
            err.println(NAME + "warning: no --key or --key-file: the built-in default key is in use, so any ArduSim "
                    + "companion on the network can command these UAVs");
        }
        if (headless) {
            ConsoleLog.warningsOnly();
        }
        CompanionStation station;
        try {
            station = new CompanionStation(config);
        } catch (UncheckedIOException | IllegalStateException e) {
            err.println(NAME + Main.oneLine(e));
            return 1;
        }
        CtrlC ctrlC = CtrlC.onSignal("companion", station::close);
        try {
            return headless ? console(station) : window(station, config);
        } finally {
            station.close();
            ctrlC.close();
        }
    }

    private int console(CompanionStation station) {
        out.println("ardusim companion: listening on port " + port + ", commands to " + broadcast
                + "; " + CompanionConsole.HELP);
        var auto = new CompanionConsole.Automation(setupWhen == null ? 0 : setupWhen, startAfterSetup,
                exitWhenEnded, yes);
        try {
            return new CompanionConsole(station, in, out, auto).run();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return RunCommand.EXIT_INTERRUPTED;
        } finally {
            out.flush();
        }
    }

    private int window(CompanionStation station, ControlConfig config) {
        try {
            GuiCommand.companionWindow(station, broadcast + ":" + config.port()).get();
            return 0;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return RunCommand.EXIT_INTERRUPTED;
        } catch (ExecutionException e) {
            System.err.println(NAME + Main.oneLine(e.getCause()));
            return 1;
        }
    }

    /** The control channel of the options; IllegalArgumentException with the one-line reason. */
    ControlConfig config() {
        if (broadcast == null || broadcast.isBlank()) {
            throw new IllegalArgumentException("control broadcast address missing: set --broadcast to your WiFi "
                    + "subnet's broadcast address, e.g. 192.168.1.255");
        }
        InetAddress b = ipv4("--broadcast", broadcast);
        InetAddress local = bind == null ? null : ipv4("--bind", bind);
        if (port < 1 || port > 65_535) {
            throw new IllegalArgumentException("--port must be 1..65535, got " + port);
        }
        if (setupWhen != null && setupWhen < 1) {
            throw new IllegalArgumentException("--setup-when must be at least 1, got " + setupWhen);
        }
        if (key != null && keyFile != null) {
            throw new IllegalArgumentException("--key and --key-file are mutually exclusive: give one of them");
        }
        ControlKey k;
        if (keyFile != null) {
            k = ControlKey.fromPassphrase(readKeyFile(keyFile));
        } else if (key != null) {
            if (key.isEmpty()) {
                throw new IllegalArgumentException("--key must not be empty");
            }
            k = ControlKey.fromPassphrase(key);
        } else {
            k = ControlKey.defaultKey();
        }
        return new ControlConfig(b, port, local, k);
    }

    private static String readKeyFile(Path file) {
        List<String> lines;
        try {
            lines = Files.readAllLines(file, StandardCharsets.UTF_8);
        } catch (IOException | UncheckedIOException e) {
            throw new IllegalArgumentException("--key-file " + file + ": cannot read it (" + Main.oneLine(e) + ")");
        }
        String first = lines.isEmpty() ? "" : lines.get(0).strip();
        if (first.isEmpty()) {
            throw new IllegalArgumentException("--key-file " + file + ": its first line (the passphrase) is empty");
        }
        return first;
    }

    /** An IPv4 literal, never looked up (no DNS). */
    static InetAddress ipv4(String option, String text) {
        var m = IPV4.matcher(text.strip());
        if (m.matches()) {
            byte[] bytes = new byte[4];
            boolean ok = true;
            for (int i = 0; i < 4; i++) {
                int v = Integer.parseInt(m.group(i + 1));
                ok &= v <= 255;
                bytes[i] = (byte) v;
            }
            if (ok) {
                try {
                    return InetAddress.getByAddress(bytes);
                } catch (UnknownHostException e) {
                    throw new IllegalStateException("4 bytes are an IPv4 address", e);
                }
            }
        }
        throw new IllegalArgumentException(option + " must be an IPv4 address such as 192.168.1.255, got '"
                + text + "'");
    }
}
