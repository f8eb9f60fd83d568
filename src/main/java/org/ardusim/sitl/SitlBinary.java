package org.ardusim.sitl;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

/**
 * Where the {@code arducopter} SITL binary is: the one lookup every caller uses (configuration validation, the
 * run, the GUI, the tests). The first of these that is given decides: the {@code --sitl PATH} flag, the
 * configuration key {@code uavs.sitlBinary}, the {@code ARDUSIM_SITL} environment variable; when none is given,
 * {@code sitl/arducopter} under one of the base directories (the working directory, the project). A path that
 * is given but is not an executable file is an error naming it, never silently passed over for the next one.
 * The binary is never shipped.
 */
public final class SitlBinary {
    /** The environment variable naming the binary. */
    public static final String ENV = "ARDUSIM_SITL";
    /** Where ArduPilot publishes builds, for the error message. */
    public static final String DOWNLOAD_HINT = "ArduPilot publishes firmware at https://firmware.ardupilot.org/Copter/"
            + " (SITL builds for Linux x86-64 under stable-x.y/SITL_x86_64_linux_gnu/ where available); or build it:"
            + " git clone https://github.com/ArduPilot/ardupilot && cd ardupilot && ./waf configure --board sitl"
            + " && ./waf copter  (the binary is build/sitl/bin/arducopter)";

    private SitlBinary() {
    }

    /**
     * Resolves the binary.
     *
     * @param flag       value of {@code --sitl}, or null
     * @param configured value of the config key, or null
     * @param env        the environment (System.getenv() in production)
     * @param baseDirs   directories that may hold {@code sitl/arducopter}, in order
     * @throws SitlException naming the places looked at and where to get the binary
     */
    public static Path locate(String flag, String configured, Map<String, String> env, Path... baseDirs)
            throws SitlException {
        String[][] given = {{"--sitl flag", flag}, {"uavs.sitlBinary (--sitl)", configured},
            {ENV + " environment variable", env.get(ENV)}};
        List<String> tried = new ArrayList<>();
        for (String[] g : given) {
            if (g[1] != null && !g[1].isBlank()) {
                Path p = Path.of(g[1].trim());
                if (usable(p)) {
                    return p.toAbsolutePath();
                }
                throw new SitlException("ArduCopter SITL binary not found: " + g[0] + " names " + p.toAbsolutePath()
                        + problem(p) + ".\nPoint it to the arducopter binary (--sitl PATH, uavs.sitlBinary or " + ENV
                        + "=PATH), or put the binary at sitl/arducopter.\n" + DOWNLOAD_HINT);
            }
        }
        for (Path base : baseDirs) {
            Path p = base.resolve("sitl").resolve("arducopter");
            if (usable(p)) {
                return p.toAbsolutePath();
            }
            tried.add("default location: " + p.toAbsolutePath() + problem(p));
        }
        throw new SitlException("ArduCopter SITL binary not found. Looked at:\n  " + String.join("\n  ", tried)
                + "\nPut the arducopter binary at sitl/arducopter, or pass --sitl PATH, or set " + ENV + "=PATH.\n"
                + DOWNLOAD_HINT);
    }

    /** {@link #locate} with the process's environment, looking for the default in the working directory. */
    public static Path locate(String configured) throws SitlException {
        return locate(null, configured, System.getenv(), Path.of(""));
    }

    private static boolean usable(Path p) {
        return Files.isRegularFile(p) && Files.isExecutable(p);
    }

    private static String problem(Path p) {
        return Files.exists(p) ? " (not an executable file)" : " (does not exist)";
    }
}
