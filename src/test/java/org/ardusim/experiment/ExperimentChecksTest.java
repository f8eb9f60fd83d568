package org.ardusim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.Map;
import org.ardusim.experiment.config.ExperimentConfig;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The SITL binary is found by its one lookup order when a configuration is checked, as the run finds it. */
class ExperimentChecksTest {
    @TempDir
    Path dir;

    private ExperimentConfig sitl(String binary) throws Exception {
        return ExperimentConfig.defaults().withAll(Map.of("uavs.backend", "SITL", "uavs.sitlBinary", binary));
    }

    private Path executable(String name) throws Exception {
        Path p = Files.createDirectories(dir.resolve(name).getParent()).resolve(dir.resolve(name).getFileName());
        Files.writeString(p, "#!/bin/sh\n");
        Files.setPosixFilePermissions(p, PosixFilePermissions.fromString("rwxr-xr-x"));
        return p;
    }

    @Test
    void theEnvironmentVariableNamesTheBinaryWhenTheConfigurationDoesNot() throws Exception {
        Path bin = executable("arducopter");
        assertThat(ExperimentChecks.problems(sitl(""), Map.of("ARDUSIM_SITL", bin.toString()), dir.resolve("x")))
                .isEmpty();
    }

    @Test
    void sitlArducopterInTheBaseDirectoryIsTheDefault() throws Exception {
        executable("sitl/arducopter");
        assertThat(ExperimentChecks.problems(sitl(""), Map.of(), dir)).isEmpty();
    }

    @Test
    void noBinaryAnywhereIsOneProblemOfTheKeySayingWhereItLooked() throws Exception {
        assertThat(ExperimentChecks.problems(sitl(""), Map.of(), dir)).singleElement().asString()
                .startsWith("uavs.sitlBinary: ArduCopter SITL binary not found")
                .contains(dir.resolve("sitl/arducopter").toString()).contains("ARDUSIM_SITL");
    }

    @Test
    void aConfiguredBinaryThatDoesNotExistIsNamedEvenWhenTheVariableIsSet() throws Exception {
        Path bin = executable("arducopter");
        assertThat(ExperimentChecks.problems(sitl(dir.resolve("gone").toString()), Map.of("ARDUSIM_SITL",
                bin.toString()), dir)).singleElement().asString().contains(dir.resolve("gone") + " (does not exist)");
    }

    @Test
    void theEmbeddedBackendNeedsNoBinary() {
        assertThat(ExperimentChecks.problems(ExperimentConfig.defaults(), Map.of(), dir)).isEmpty();
    }
}
