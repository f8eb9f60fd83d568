package org.ardusim.gui;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import org.junit.jupiter.api.Test;

/** The GUI sees the experiment only through snapshots (protocol drawings come through the SPI's MapDrawing). */
class GuiLayeringTest {
    private static final JavaClasses GUI = new ClassFileImporter()
            .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS).importPackages("org.ardusim.gui");

    @Test
    void guiUsesNoVehicleControllerLinkOrRadioInternals() {
        noClasses().should().dependOnClassesThat().resideInAnyPackage("org.ardusim.vehicle..", "org.ardusim.copter..",
                "org.ardusim.link..", "org.ardusim.radio..", "org.ardusim.mavlink..", "org.ardusim.sitl..")
                .allowEmptyShould(true).check(GUI);
    }
}
