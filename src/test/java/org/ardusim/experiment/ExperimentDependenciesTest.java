package org.ardusim.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.classes;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;

/**
 * The configuration, the collision detector and the results writers stay neutral: they never see vehicles,
 * controllers, radios or protocols (the runner adapts those into their records). See each package-info.java.
 */
class ExperimentDependenciesTest {
    private static final JavaClasses EXPERIMENT = new ClassFileImporter()
            .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS)
            .importPackages("org.ardusim.experiment");

    @Test
    void theCollisionDetectorUsesOnlyTheJdk() {
        classes().that().resideInAPackage("org.ardusim.experiment.collision..")
                .should().onlyDependOnClassesThat().resideInAnyPackage("org.ardusim.experiment.collision..", "java..")
                .check(EXPERIMENT);
    }

    @Test
    void theConfigurationUsesOnlyMissionsTheClockGsonAndTheJdk() {
        classes().that().resideInAPackage("org.ardusim.experiment.config..")
                .should().onlyDependOnClassesThat().resideInAnyPackage("org.ardusim.experiment.config..",
                        "org.ardusim.mission..", "org.ardusim.time..", "com.google.gson..", "java..")
                .check(EXPERIMENT);
    }

    @Test
    void theResultsWritersUseOnlyTheirNeighboursMissionsPicturesGsonAndTheJdk() {
        classes().that().resideInAPackage("org.ardusim.experiment.output..")
                .should().onlyDependOnClassesThat().resideInAnyPackage("org.ardusim.experiment.output..",
                        "org.ardusim.experiment.config..", "org.ardusim.experiment.collision..",
                        "org.ardusim.mission..", "org.ardusim.plot..", "com.google.gson..", "java..")
                .check(EXPERIMENT);
    }

    @Test
    void everyExperimentPackageHasAPackageInfo() {
        for (String p : new String[] {"", "/config", "/collision", "/output"}) {
            assertThat(Path.of("src/main/java/org/ardusim/experiment" + p + "/package-info.java"))
                    .as("package-info of experiment" + p).exists();
        }
        assertThat(Files.exists(Path.of("docs/results.md"))).isTrue();
    }
}
