package org.ardusim.copter;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.classes;
import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;

import com.tngtech.archunit.core.importer.ImportOption;
import com.tngtech.archunit.junit.AnalyzeClasses;
import com.tngtech.archunit.junit.ArchTest;
import com.tngtech.archunit.lang.ArchRule;

/**
 * copter → link → mavlink (copter may use mission geodesy; both the experiment clock); sitl → link/mavlink; nobody
 * here sees vehicle.
 */
@AnalyzeClasses(packages = {"org.ardusim.copter", "org.ardusim.link", "org.ardusim.sitl"},
        importOptions = ImportOption.DoNotIncludeTests.class)
class CopterDependencyTest {
    @ArchTest
    static final ArchRule linkUsesOnlyMavlinkAndTheClock = classes().that().resideInAPackage("org.ardusim.link..")
            .should().onlyDependOnClassesThat().resideInAnyPackage("org.ardusim.link..", "org.ardusim.mavlink..",
                    "org.ardusim.time..", "java..", "org.slf4j..", "com.fazecast.jSerialComm..");   // SerialLink (DESIGN: link/ owns serial)

    @ArchTest
    static final ArchRule copterUsesLinkMavlinkAndGeodesy = classes().that().resideInAPackage("org.ardusim.copter..")
            .should().onlyDependOnClassesThat().resideInAnyPackage("org.ardusim.copter..", "org.ardusim.link..",
                    "org.ardusim.mavlink..", "org.ardusim.mission..", "org.ardusim.time..", "java..", "org.slf4j..");

    @ArchTest
    static final ArchRule sitlUsesLinkAndMavlink = classes().that().resideInAPackage("org.ardusim.sitl..")
            .should().onlyDependOnClassesThat().resideInAnyPackage("org.ardusim.sitl..", "org.ardusim.link..",
                    "org.ardusim.mavlink..", "java..", "org.slf4j..");

    @ArchTest
    static final ArchRule nothingHereSeesTheEmbeddedFleet = noClasses().that()
            .resideInAnyPackage("org.ardusim.copter..", "org.ardusim.link..", "org.ardusim.sitl..")
            .should().dependOnClassesThat().resideInAPackage("org.ardusim.vehicle..");
}
