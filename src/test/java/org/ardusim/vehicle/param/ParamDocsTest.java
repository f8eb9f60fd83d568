package org.ardusim.vehicle.param;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import org.junit.jupiter.api.Test;

/** docs/params.md is generated from the registry; run with -Dardusim.regen=true to rewrite it. */
class ParamDocsTest {
    @Test
    void paramsDocIsCurrent() throws Exception {
        Path doc = Paths.get("docs/params.md");
        String want = ParamDocs.markdown(ParamTable.standard());
        if (Boolean.getBoolean("ardusim.regen")) {
            Files.createDirectories(doc.getParent());
            Files.writeString(doc, want, StandardCharsets.UTF_8);
        }
        assertThat(Files.exists(doc)).as("docs/params.md exists").isTrue();
        assertThat(Files.readString(doc, StandardCharsets.UTF_8))
                .as("docs/params.md is stale: regenerate with mvn test -Dtest=ParamDocsTest -Dardusim.regen=true")
                .isEqualTo(want);
    }

    @Test
    void registryHasSitlsParametersAndTheRequiredOnes() {
        ParamTable t = ParamTable.standard();
        assertThat(t.size()).isGreaterThanOrEqualTo(1349);
        for (String n : new String[] {"MAV_SYSID", "WPNAV_SPEED", "WPNAV_SPEED_UP", "WPNAV_SPEED_DN",
            "WPNAV_ACCEL", "WPNAV_ACCEL_Z", "WPNAV_JERK", "WPNAV_RADIUS", "LOIT_SPEED", "LAND_SPEED", "LAND_SPEED_HIGH",
            "RTL_ALT", "RTL_ALT_FINAL", "RTL_SPEED", "RTL_LOIT_TIME", "ANGLE_MAX", "PILOT_SPEED_UP", "PILOT_SPEED_DN",
            "DISARM_DELAY", "FS_THR_ENABLE", "BATT_FS_LOW_ACT", "BATT_LOW_MAH", "BATT_CAPACITY", "WP_YAW_BEHAVIOR",
            "SIM_WIND_SPD", "SIM_WIND_DIR", "SIM_WIND_TURB", "MAV1_POSITION", "MAV1_EXT_STAT"}) {
            assertThat(t.indexOf(n)).as(n).isGreaterThanOrEqualTo(0);
        }
        assertThat(t.indexOf("SYSID_THISMAV")).as("4.7 names only").isEqualTo(-1);
        assertThat(t.indexOf("SR0_POSITION")).as("4.7 names only").isEqualTo(-1);
        assertThat(t.def(t.indexOf("WPNAV_SPEED")).defaultValue()).isEqualTo(1000f);
        assertThat(t.def(t.indexOf("LAND_SPEED")).defaultValue()).isEqualTo(50f);
        assertThat(t.def(t.indexOf("RTL_ALT")).defaultValue()).isEqualTo(1500f);
    }
}
