package org.ardusim.vehicle;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.classes;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import org.junit.jupiter.api.Test;

/** The vehicle package may use only org.ardusim.mavlink, the experiment clock (org.ardusim.time), the JDK and SLF4J. */
class VehicleDependenciesTest {
    @Test
    void vehicleDependsOnlyOnMavlinkJdkAndSlf4j() {
        JavaClasses main = new ClassFileImporter().withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS)
                .importPackages("org.ardusim.vehicle");
        classes().that().resideInAPackage("org.ardusim.vehicle..")
                .should().onlyDependOnClassesThat().resideInAnyPackage("org.ardusim.vehicle..", "org.ardusim.mavlink..",
                        "org.ardusim.time..", "java..", "javax..", "org.slf4j..", "jdk.internal..", "")
                .check(main);
    }
}
