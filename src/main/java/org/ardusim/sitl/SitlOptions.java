package org.ardusim.sitl;

import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Map;

/**
 * How to launch N SITL copters.
 *
 * @param binary          the arducopter executable
 * @param count           number of instances (UAV i is instance {@code -I i}, system id i+1)
 * @param basePort        TCP port of instance 0 (5760 = SITL's own; others use {@code --base-port})
 * @param speedup         {@code --speedup}
 * @param homes           home per UAV (the last repeats)
 * @param defaultsFiles   the user's parameter files, passed to {@code --defaults} after ArduSim's built-in ones
 *                        ({@link SitlLauncher#BUILT_IN_DEFAULTS}) and before the per-UAV overrides
 * @param overrides       parameters for every UAV, written to its own file after the defaults
 * @param windSpeedMps    SIM_WIND_SPD
 * @param windDirDeg      SIM_WIND_DIR (where the wind comes from)
 * @param logging         keep ArduPilot's dataflash logs (LOG_BACKEND_TYPE 1); off by default
 * @param workRoot        parent of the per-UAV working directories; null = /dev/shm when writable, else tmp
 * @param logDir          where each process's output goes ({@code sitl-i.log}); null = its working directory
 * @param parallelism     instances started at once
 * @param startTimeout    longest wait for an instance to listen
 * @param sysidFlag       pass {@code --sysid N} (SITL 4.x); else SYSID_THISMAV/MAV_SYSID go into the overrides
 */
public record SitlOptions(Path binary, int count, int basePort, double speedup, List<SitlHome> homes,
                          List<Path> defaultsFiles, Map<String, Double> overrides, double windSpeedMps,
                          double windDirDeg, boolean logging, Path workRoot, Path logDir, int parallelism,
                          Duration startTimeout, boolean sysidFlag) {
    /** SITL's own base port. */
    public static final int SITL_BASE_PORT = 5760;

    public SitlOptions {
        if (count < 1 || count > 255) {
            throw new IllegalArgumentException("SITL count must be 1..255: " + count);
        }
        if (basePort < 1 || basePort + 10L * (count - 1) + 2 > 65535) {
            throw new IllegalArgumentException("ports from " + basePort + " for " + count + " instances do not fit");
        }
        if (!(speedup > 0)) {
            throw new IllegalArgumentException("speed-up must be positive: " + speedup);
        }
        homes = homes == null || homes.isEmpty() ? List.of(SitlHome.VALENCIA) : List.copyOf(homes);
        defaultsFiles = defaultsFiles == null ? List.of() : List.copyOf(defaultsFiles);
        overrides = overrides == null ? Map.of() : Map.copyOf(overrides);
        parallelism = Math.max(1, parallelism);
        startTimeout = startTimeout == null ? Duration.ofSeconds(60) : startTimeout;
    }

    /** Defaults: base port 5760, speed-up 1, Valencia home, no extra parameter files, no wind, 4 at once. */
    public static SitlOptions of(Path binary, int count) {
        return new SitlOptions(binary, count, SITL_BASE_PORT, 1, List.of(SitlHome.VALENCIA), List.of(), Map.of(), 0,
                0, false, null, null, 4, Duration.ofSeconds(60), true);
    }

    public SitlOptions withBasePort(int p) {
        return new SitlOptions(binary, count, p, speedup, homes, defaultsFiles, overrides, windSpeedMps, windDirDeg,
                logging, workRoot, logDir, parallelism, startTimeout, sysidFlag);
    }

    public SitlOptions withSpeedup(double s) {
        return new SitlOptions(binary, count, basePort, s, homes, defaultsFiles, overrides, windSpeedMps, windDirDeg,
                logging, workRoot, logDir, parallelism, startTimeout, sysidFlag);
    }

    public SitlOptions withHomes(List<SitlHome> h) {
        return new SitlOptions(binary, count, basePort, speedup, h, defaultsFiles, overrides, windSpeedMps,
                windDirDeg, logging, workRoot, logDir, parallelism, startTimeout, sysidFlag);
    }

    public SitlOptions withDefaults(List<Path> files) {
        return new SitlOptions(binary, count, basePort, speedup, homes, files, overrides, windSpeedMps, windDirDeg,
                logging, workRoot, logDir, parallelism, startTimeout, sysidFlag);
    }

    public SitlOptions withOverrides(Map<String, Double> o) {
        return new SitlOptions(binary, count, basePort, speedup, homes, defaultsFiles, o, windSpeedMps, windDirDeg,
                logging, workRoot, logDir, parallelism, startTimeout, sysidFlag);
    }

    public SitlOptions withWind(double speedMps, double dirDeg) {
        return new SitlOptions(binary, count, basePort, speedup, homes, defaultsFiles, overrides, speedMps, dirDeg,
                logging, workRoot, logDir, parallelism, startTimeout, sysidFlag);
    }

    public SitlOptions withLogging(boolean on) {
        return new SitlOptions(binary, count, basePort, speedup, homes, defaultsFiles, overrides, windSpeedMps,
                windDirDeg, on, workRoot, logDir, parallelism, startTimeout, sysidFlag);
    }

    public SitlOptions withDirs(Path work, Path logs) {
        return new SitlOptions(binary, count, basePort, speedup, homes, defaultsFiles, overrides, windSpeedMps,
                windDirDeg, logging, work, logs, parallelism, startTimeout, sysidFlag);
    }

    public SitlOptions withParallelism(int n, Duration timeout) {
        return new SitlOptions(binary, count, basePort, speedup, homes, defaultsFiles, overrides, windSpeedMps,
                windDirDeg, logging, workRoot, logDir, n, timeout, sysidFlag);
    }

    public SitlOptions withSysidFlag(boolean on) {
        return new SitlOptions(binary, count, basePort, speedup, homes, defaultsFiles, overrides, windSpeedMps,
                windDirDeg, logging, workRoot, logDir, parallelism, startTimeout, on);
    }

    /** The home of UAV i. */
    public SitlHome home(int i) {
        return homes.get(Math.min(i, homes.size() - 1));
    }
}
