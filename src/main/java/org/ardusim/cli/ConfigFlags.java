package org.ardusim.cli;

import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import org.ardusim.experiment.ExperimentChecks;
import org.ardusim.experiment.config.ConfigException;
import org.ardusim.experiment.config.ExperimentConfig;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * {@code --config FILE} and the {@link ExperimentFlags} over it: the flags of the roles that configure one
 * experiment, {@code run} and {@code gui} (a picocli mixin).
 */
final class ConfigFlags {
    @Option(names = "--config", paramLabel = "FILE", description = "Configuration file (JSON, see docs/config.md).")
    Path configFile;

    @Mixin
    ExperimentFlags experiment = new ExperimentFlags();

    /**
     * The configuration the flags describe: the file (else every default) with each flag's key set over it.
     *
     * @throws ConfigException naming the file, the key or the flag, one problem a line
     */
    ExperimentConfig config() throws ConfigException {
        ExperimentConfig base = configFile == null ? ExperimentConfig.defaults() : ExperimentConfig.load(configFile);
        return experiment.applyTo(base);
    }

    /**
     * Of {@link ExperimentChecks#problems} of {@code config}, those about a key a flag set (each problem starts
     * with its key): what the user typed on this command line.
     */
    List<String> problemsOfFlags(ExperimentConfig config) throws ConfigException {
        Set<String> keys = experiment.overrides().keySet();
        return ExperimentChecks.problems(config).stream()
                .filter(p -> keys.stream().anyMatch(k -> p.startsWith(k + " ") || p.startsWith(k + ":")))
                .toList();
    }
}
