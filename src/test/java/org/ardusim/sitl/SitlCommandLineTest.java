package org.ardusim.sitl;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class SitlCommandLineTest {
    @TempDir
    Path tmp;

    SitlOptions base() {
        return SitlOptions.of(Path.of("/opt/sitl/arducopter"), 3).withDefaults(List.of(Path.of("/p/copter.parm")));
    }

    @Test
    void instanceCommandLineHasEveryOptionTheIssueAsks() {
        List<String> c = SitlCommandLine.command(base().withSpeedup(5), 2, Path.of("/w/copter.parm"),
                Path.of("/w/uav-2/o.parm"));
        assertThat(c).containsExactly("/opt/sitl/arducopter", "-S", "--model", "+", "--speedup", "5", "--home",
                "39.4820000,-0.3460000,10.00,0.0", "-I", "2", "--sysid", "3", "--defaults",
                "/w/copter.parm,/p/copter.parm,/w/uav-2/o.parm");
    }

    @Test
    void portPlanIsTenApartFromSitlsBase() {
        SitlOptions o = base();
        assertThat(SitlCommandLine.port(o, 0)).isEqualTo(5760);
        assertThat(SitlCommandLine.port(o, 2)).isEqualTo(5780);
        assertThat(SitlCommandLine.portsOf(o, 1)).containsExactly(5770, 5772, 5773);
    }

    @Test
    void anotherBasePortGivesEachInstanceItsOwnBasePortAfterItsInstanceNumber() {
        // SITL adds 10·I only to its default base port: a --base-port after -I is taken exactly
        SitlOptions o = base().withBasePort(34000);
        assertThat(SitlCommandLine.command(o, 0, null, Path.of("/o.parm"))).containsSubsequence("-I", "0", "--base-port",
                "34000", "--rc-in-port", "34005");
        assertThat(SitlCommandLine.command(o, 2, null, Path.of("/o.parm"))).containsSubsequence("-I", "2", "--base-port",
                "34020", "--rc-in-port", "34025");
        assertThat(SitlCommandLine.port(o, 1)).isEqualTo(34010);
        assertThat(SitlCommandLine.portsOf(o, 1)).containsExactly(34010, 34012, 34013);
    }

    @Test
    void sitlsOwnBasePortLeavesThePortsToTheInstanceNumber() {
        assertThat(SitlCommandLine.command(base(), 1, null, Path.of("/o.parm"))).doesNotContain("--base-port",
                "--rc-in-port");
        assertThat(SitlCommandLine.rcinPort(base(), 1)).isEqualTo(5511);
    }

    @Test
    void theBuiltInParametersHaveWhatSitlsPreArmChecksAskFor() {
        String parm = SitlLauncher.builtInDefaultsText();
        // "PreArm: Motors: Check frame class and type" without the airframe; "3D Accel calibration needed" while
        // an accelerometer's offsets or scale factors are exactly zero (AP_InertialSensor::accel_calibrated_ok_all)
        assertThat(parm).containsPattern("(?m)^FRAME_CLASS\\s+1$").containsPattern("(?m)^FRAME_TYPE\\s+0$");
        for (String acc : List.of("INS_ACC", "INS_ACC2")) {
            for (String axis : List.of("X", "Y", "Z")) {
                assertThat(parm).containsPattern("(?m)^" + acc + "OFFS_" + axis + "\\s+0\\.001$")
                        .containsPattern("(?m)^" + acc + "SCAL_" + axis + "\\s+1\\.001$");
            }
        }
        assertThat(parm).containsPattern("(?m)^FS_THR_ENABLE\\s+0$").containsPattern("(?m)^LOG_BACKEND_TYPE\\s+0$");
    }

    @Test
    void homesRepeatTheLastOne() {
        SitlOptions o = base().withHomes(List.of(new SitlHome(40, -3, 600, 90)));
        assertThat(SitlCommandLine.command(o, 2, null, Path.of("/o"))).contains("40.0000000,-3.0000000,600.00,90.0");
    }

    @Test
    void overridesCarryWindLoggingAndUserParameters() {
        String text = SitlCommandLine.overrideFileText(base().withWind(3.5, 270).withLogging(true)
                .withOverrides(Map.of("WPNAV_SPEED", 800.0)), 0);
        assertThat(text).contains("SIM_WIND_SPD     3.5", "SIM_WIND_DIR     270", "LOG_BACKEND_TYPE 1",
                "WPNAV_SPEED      800").doesNotContain("SYSID_THISMAV");
    }

    @Test
    void withoutTheSysidFlagTheSystemIdGoesIntoTheParameters() {
        SitlOptions o = base().withSysidFlag(false);
        assertThat(SitlCommandLine.command(o, 4, null, Path.of("/o"))).doesNotContain("--sysid");
        assertThat(SitlCommandLine.overridesOf(o, 4)).containsEntry("SYSID_THISMAV", 5.0);
    }

    @Test
    void badOptionsAreRefused() {
        assertThatThrownBy(() -> SitlOptions.of(Path.of("x"), 0)).hasMessageContaining("1..255");
        assertThatThrownBy(() -> SitlOptions.of(Path.of("x"), 2).withSpeedup(0)).hasMessageContaining("speed-up");
        assertThatThrownBy(() -> SitlOptions.of(Path.of("x"), 10).withBasePort(65530)).hasMessageContaining("fit");
    }

    @Test
    void binaryIsFoundFlagFirstThenConfigThenEnvironmentThenDefault() throws Exception {
        Path a = exe("a");
        Path b = exe("b");
        Path c = exe("c");
        Files.createDirectories(tmp.resolve("sitl"));
        Path d = exe("sitl/arducopter");
        Map<String, String> env = Map.of(SitlBinary.ENV, c.toString());
        assertThat(SitlBinary.locate(a.toString(), b.toString(), env, tmp)).isEqualTo(a);
        assertThat(SitlBinary.locate(null, b.toString(), env, tmp)).isEqualTo(b);
        assertThat(SitlBinary.locate(null, null, env, tmp)).isEqualTo(c);
        assertThat(SitlBinary.locate(null, null, Map.of(), tmp)).isEqualTo(d);
        assertThat(SitlBinary.locate(null, "", Map.of(SitlBinary.ENV, " "), tmp.resolve("nowhere"), tmp))
                .as("blank values are not given; the default is looked for in each base directory").isEqualTo(d);
    }

    @Test
    void aGivenPathThatIsNoBinaryIsAnErrorNotPassedOverForTheNext() throws Exception {
        Path c = exe("c");
        assertThatThrownBy(() -> SitlBinary.locate(null, "/nope/arducopter", Map.of(SitlBinary.ENV, c.toString()),
                tmp)).isInstanceOf(SitlException.class)
                .hasMessageContaining("uavs.sitlBinary (--sitl) names /nope/arducopter (does not exist)");
        Path notExe = Files.writeString(tmp.resolve("plain"), "x");
        assertThatThrownBy(() -> SitlBinary.locate(null, null, Map.of(SitlBinary.ENV, notExe.toString()), tmp))
                .hasMessageContaining("ARDUSIM_SITL environment variable names " + notExe + " (not an executable");
    }

    @Test
    void missingBinarySaysWhereItLookedAndWhereToGetIt() {
        assertThatThrownBy(() -> SitlBinary.locate(null, null, Map.of(), tmp))
                .isInstanceOf(SitlException.class)
                .hasMessageContaining(tmp.resolve("sitl/arducopter") + " (does not exist)")
                .hasMessageContaining("--sitl PATH")
                .hasMessageContaining("ARDUSIM_SITL")
                .hasMessageContaining("firmware.ardupilot.org");
    }

    private Path exe(String name) throws Exception {
        Path p = tmp.resolve(name);
        Files.writeString(p, "#!/bin/sh\n");
        Files.setPosixFilePermissions(p, PosixFilePermissions.fromString("rwxr-xr-x"));
        return p;
    }
}
