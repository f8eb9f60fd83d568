package org.ardusim.sitl;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

/**
 * Where the {@code arducopter} SITL binary is. Looked up in this order: the {@code --sitl PATH} flag, the
 * configuration key {@code sitl.binary}, the {@code ARDUSIM_SITL} environment variable, then
 * {@code sitl/arducopter} under the project (or working) directory. The binary is never shipped.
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
     * @param baseDir    directory holding {@code sitl/arducopter}
     * @throws SitlException naming every place looked at and where to get the binary
     */
    public static Path locate(String flag, String configured, Map<String, String> env, Path baseDir)
            throws SitlException {
        List<String> tried = new ArrayList<>();
        String[][] candidates = {{"--sitl flag", flag}, {"config key sitl.binary", configured},
            {ENV + " environment variable", env.get(ENV)},
            {"default location", baseDir.resolve("sitl").resolve("arducopter").toString()}};
        for (String[] c : candidates) {
            if (c[1] == null || c[1].isBlank()) {
                continue;
            }
            Path p = Path.of(c[1].trim());
            if (Files.isRegularFile(p) && Files.isExecutable(p)) {
                return p.toAbsolutePath();
            }
            tried.add(c[0] + ": " + p.toAbsolutePath() + (Files.exists(p) ? " (not an executable file)"
                    : " (does not exist)"));
        }
        throw new SitlException("ArduCopter SITL binary not found. Looked at:\n  " + String.join("\n  ", tried)
                + "\nPut the arducopter binary at sitl/arducopter, or pass --sitl PATH, or set " + ENV + "=PATH.\n"
                + DOWNLOAD_HINT);
    }
}
