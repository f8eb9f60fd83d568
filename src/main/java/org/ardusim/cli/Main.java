package org.ardusim.cli;

import java.awt.GraphicsEnvironment;
import picocli.CommandLine;
import picocli.CommandLine.Command;

/** Entry point: one subcommand per role. With no role, the GUI when a display exists, else the usage. */
@Command(name = "ardusim",
        mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        description = "Multi-UAV simulator: fly virtual ArduCopter fleets, simulate their WiFi radio, "
                + "and run the same protocol code on real multicopters.",
        subcommands = {
            GuiCommand.class,
            RunCommand.class,
            BatchCommand.class,
            StudyCommand.class,
            VehiclesCommand.class,
            UavCommand.class,
            CompanionCommand.class,
            CommandLine.HelpCommand.class
        })
public final class Main implements java.util.concurrent.Callable<Integer> {
    /** Exit code for usage errors and roles that are not built yet. */
    public static final int EXIT_USAGE = 2;

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    /** Roles without a window: their JVM is headless, so results pictures draw even with a dead DISPLAY. */
    private static final java.util.Set<String> WINDOWLESS = java.util.Set.of("run", "batch", "vehicles", "uav");

    public static void main(String[] args) {
        if (args.length > 0 && WINDOWLESS.contains(args[0])) {
            System.setProperty("java.awt.headless", "true");
        }
        org.ardusim.time.VirtualThreads.carriers(1);   // one experiment at a time; batch --jobs K asks for K
        System.exit(execute(args));
    }

    /** Runs the command line and returns the exit code (tests call this instead of {@link #main}). */
    public static int execute(String... args) {
        return execute(CommandLine.defaultFactory(), args);
    }

    /** As {@link #execute(String...)}, the commands made by {@code factory} (tests inject their input and output). */
    static int execute(CommandLine.IFactory factory, String... args) {
        CommandLine cli = new CommandLine(new Main(), factory);
        cli.setExecutionExceptionHandler((ex, cmd, parsed) -> {
            cmd.getErr().println("ardusim: " + oneLine(ex));
            return 1;
        });
        cli.setParameterExceptionHandler((ex, rejected) -> {
            ex.getCommandLine().getErr().println(usageError(ex));
            return EXIT_USAGE;
        });
        return cli.execute(args);
    }

    /**
     * A flag picocli refused, in one line naming the role, the reason, the likely flag meant and where the flags
     * are listed: {@code ardusim gui: Unknown option: '--mission'; did you mean --missions? (see ardusim gui --help)}.
     */
    static String usageError(CommandLine.ParameterException ex) {
        String role = ex.getCommandLine().getCommandSpec().qualifiedName();
        StringBuilder b = new StringBuilder(role).append(": ").append(oneLine(ex));
        if (ex instanceof CommandLine.UnmatchedArgumentException u && !u.getSuggestions().isEmpty()) {
            b.append("; did you mean ").append(String.join(" or ", u.getSuggestions())).append('?');
        }
        return b.append(" (see ").append(role).append(" --help)").toString();
    }

    static String oneLine(Throwable ex) {
        String m = ex.getMessage();
        return m == null || m.isBlank() ? ex.getClass().getSimpleName() : m.lines().findFirst().orElse(m);
    }

    @Override
    public Integer call() {
        if (displayAvailable()) {
            return new GuiCommand().call();
        }
        spec.commandLine().usage(spec.commandLine().getErr());
        spec.commandLine().getErr().println();
        spec.commandLine().getErr().println("No display found: name a role, for example 'ardusim run --help'.");
        return EXIT_USAGE;
    }

    static boolean displayAvailable() {
        return !GraphicsEnvironment.isHeadless()
                && (System.getenv("DISPLAY") != null || System.getenv("WAYLAND_DISPLAY") != null
                    || !System.getProperty("os.name", "").toLowerCase(java.util.Locale.ROOT).contains("linux"));
    }
}
