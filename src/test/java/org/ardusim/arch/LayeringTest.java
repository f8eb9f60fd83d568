package org.ardusim.arch;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.classes;
import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * Dependencies point one way (DESIGN.md): gui/cli on top, mavlink and the experiment clock ({@code time}) at the
 * bottom, nothing imports gui.
 * The mission package has its own, stricter rule in {@code MissionDependenciesTest}.
 */
class LayeringTest {
    private static JavaClasses production;

    @BeforeAll
    static void importProductionClasses() {
        production = new ClassFileImporter()
                .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS)
                .importPackages("org.ardusim");
    }

    private static void forbid(String pkg, String... forbidden) {
        noClasses().that().resideInAPackage(pkg + "..")
                .should().dependOnClassesThat().resideInAnyPackage(forbidden)
                .allowEmptyShould(true)
                .check(production);
    }

    /** The experiment clock is the bottom of the graph: every layer may use it, it uses only the JDK. */
    @Test
    void timeKnowsNothingElseOfArduSim() {
        classes().that().resideInAPackage("org.ardusim.time..")
                .should().onlyDependOnClassesThat().resideInAnyPackage("org.ardusim.time..", "java..")
                .check(production);
    }

    @Test
    void mavlinkKnowsNothingElseOfArduSim() {
        forbid("org.ardusim.mavlink", "org.ardusim.link..", "org.ardusim.copter..", "org.ardusim.vehicle..",
                "org.ardusim.sitl..", "org.ardusim.radio..", "org.ardusim.mission..", "org.ardusim.protocol..",
                "org.ardusim.experiment..", "org.ardusim.gui..", "org.ardusim.cli..");
    }

    @Test
    void radioIsIndependentOfVehiclesAndControllers() {
        forbid("org.ardusim.radio", "org.ardusim.mavlink..", "org.ardusim.link..", "org.ardusim.copter..",
                "org.ardusim.vehicle..", "org.ardusim.sitl..", "org.ardusim.mission..", "org.ardusim.protocol..",
                "org.ardusim.experiment..", "org.ardusim.gui..", "org.ardusim.cli..");
    }

    @Test
    void vehicleUsesOnlyTheCodec() {
        forbid("org.ardusim.vehicle", "org.ardusim.link..", "org.ardusim.copter..", "org.ardusim.sitl..",
                "org.ardusim.radio..", "org.ardusim.mission..", "org.ardusim.protocol..", "org.ardusim.experiment..",
                "org.ardusim.gui..", "org.ardusim.cli..");
    }

    @Test
    void linkCarriesBytesOnly() {
        forbid("org.ardusim.link", "org.ardusim.copter..", "org.ardusim.vehicle..", "org.ardusim.sitl..",
                "org.ardusim.radio..", "org.ardusim.protocol..", "org.ardusim.experiment..", "org.ardusim.gui..",
                "org.ardusim.cli..");
    }

    @Test
    void copterNeverSeesTheEmbeddedFleetOrAbove() {
        forbid("org.ardusim.copter", "org.ardusim.vehicle..", "org.ardusim.protocol..", "org.ardusim.experiment..",
                "org.ardusim.gui..", "org.ardusim.cli..");
    }

    @Test
    void protocolCodeSeesNoSitlSocketsOrSwing() {
        forbid("org.ardusim.protocol", "org.ardusim.vehicle..", "org.ardusim.sitl..", "org.ardusim.link..",
                "org.ardusim.experiment..", "org.ardusim.gui..", "org.ardusim.cli..", "javax.swing..", "java.awt..",
                "java.net..");
    }

    /**
     * The command line reaches the GUI through one door, {@code GuiCommand} (the simulator's windows and the
     * companion's window); every other role and helper of {@code cli} uses plain packages only.
     */
    @Test
    void cliReachesTheGuiOnlyThroughGuiCommand() {
        noClasses().that().resideInAPackage("org.ardusim.cli")
                .and().haveNameNotMatching("org\\.ardusim\\.cli\\.GuiCommand(\\$.*)?")
                .should().dependOnClassesThat().resideInAPackage("org.ardusim.gui..")
                .allowEmptyShould(true)
                .check(production);
    }

    @Test
    void picturesAreHeadlessAndNeutral() {
        forbid("org.ardusim.plot", "javax.swing..", "org.ardusim.gui..", "org.ardusim.cli..",
                "org.ardusim.experiment..", "org.ardusim.protocol..", "org.ardusim.vehicle..", "org.ardusim.sitl..",
                "org.ardusim.copter..", "org.ardusim.link..", "org.ardusim.radio..", "org.ardusim.mavlink..",
                "java.net..");
    }

    @Test
    void nothingImportsTheGui() {
        noClasses().that().resideOutsideOfPackages("org.ardusim.gui..", "org.ardusim.cli..")
                .should().dependOnClassesThat().resideInAPackage("org.ardusim.gui..")
                .allowEmptyShould(true)
                .check(production);
    }
}
