package org.ardusim.mission;

import static com.tngtech.archunit.core.domain.JavaClass.Predicates.resideInAnyPackage;
import static com.tngtech.archunit.core.domain.properties.HasName.Predicates.name;
import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.classes;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import org.junit.jupiter.api.Test;

/** The mission package knows only MAVLink constants, the JDK and SLF4J (see package-info.java). */
class MissionDependenciesTest {
    private static final JavaClasses MISSION = new ClassFileImporter()
            .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS)
            .importPackages("org.ardusim.mission");

    @Test
    void missionCodeImportsOnlyMavlinkConstantsTheJdkAndSlf4j() {
        classes().that().resideInAPackage("org.ardusim.mission..")
                .should().onlyDependOnClassesThat(
                        resideInAnyPackage("org.ardusim.mission..", "java..", "javax.xml..", "org.xml.sax..",
                                "org.slf4j..")
                        .or(name("org.ardusim.mavlink.MavCmd"))
                        .or(name("org.ardusim.mavlink.MavFrame")))
                .check(MISSION);
    }

    @Test
    void geodesyImportsOnlyTheJdk() {
        classes().that().resideInAPackage("org.ardusim.mission.geo..")
                .should().onlyDependOnClassesThat().resideInAnyPackage("org.ardusim.mission.geo..", "java..")
                .check(MISSION);
    }
}
