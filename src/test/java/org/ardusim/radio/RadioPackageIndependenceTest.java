package org.ardusim.radio;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.classes;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import org.junit.jupiter.api.Test;

class RadioPackageIndependenceTest {

    @Test
    void theRadioPackageDependsOnlyOnTheJdkSlf4jAndTheExperimentClock() {
        JavaClasses radio = new ClassFileImporter()
                .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS)
                .importPackages("org.ardusim.radio");
        classes().that().resideInAPackage("org.ardusim.radio..")
                .should().onlyDependOnClassesThat().resideInAnyPackage("org.ardusim.radio..", "java..", "org.slf4j..",
                        "org.ardusim.time..")
                .check(radio);
    }
}
