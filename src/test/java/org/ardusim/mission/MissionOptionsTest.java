package org.ardusim.mission;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

class MissionOptionsTest {

    @Test
    void defaultsAreThoseOfTheDesign() {
        MissionOptions o = MissionOptions.defaults();
        assertThat(o.end()).isEqualTo(MissionEnd.UNMODIFIED);
        assertThat(o.rtlAltitudeM()).isEqualTo(15.0);
        assertThat(o.minAltitudeM()).isEqualTo(5.0);
        assertThat(o.altitudeOverrideM()).isEmpty();
        assertThat(o.waypointDelayS()).isZero();
        assertThat(o.acceptanceRadiusCm()).isEqualTo(200.0);
        assertThat(o.yawBehavior()).isEqualTo(YawBehavior.FACE_NEXT_WAYPOINT_EXCEPT_RTL);
        assertThat(o.speedMps()).isEmpty();
    }

    @Test
    void negativeSpeedIsRefusedWithItsValueAndUnit() {
        assertThatThrownBy(() -> MissionOptions.defaults().withSpeedMps(-3))
                .isInstanceOf(IllegalArgumentException.class).hasMessage("speed must be ≥ 0 m/s, got -3");
    }

    @Test
    void everyBadValueIsRefusedWithAClearMessage() {
        MissionOptions d = MissionOptions.defaults();
        assertThatThrownBy(() -> d.withMinAltitudeM(-1)).hasMessage("minimum altitude must be ≥ 0 m, got -1");
        assertThatThrownBy(() -> d.withRtlAltitudeM(0)).hasMessage("RTL altitude must be > 0 m, got 0");
        assertThatThrownBy(() -> d.withAltitudeOverrideM(-2.5)).hasMessage("altitude override must be > 0 m, got -2.5");
        assertThatThrownBy(() -> d.withWaypointDelayS(Double.NaN)).hasMessage("waypoint delay must be ≥ 0 s, got NaN");
        assertThatThrownBy(() -> d.withAcceptanceRadiusCm(-50)).hasMessage("acceptance radius must be ≥ 0 cm, got -50");
    }

    @Test
    void vehicleParametersCarryYawRadiusAndSpeedInArduPilotUnits() {
        MissionOptions o = MissionOptions.defaults().withYawBehavior(YawBehavior.NEVER_CHANGE).withSpeedMps(10);
        assertThat(o.vehicleParameters()).containsExactly(java.util.Map.entry("WP_YAW_BEHAVIOR", 0.0),
                java.util.Map.entry("WPNAV_RADIUS", 200.0), java.util.Map.entry("WPNAV_SPEED", 1000.0));
    }

    @Test
    void yawBehaviourValuesAreThoseOfWpYawBehavior() {
        assertThat(YawBehavior.values()).extracting(YawBehavior::paramValue).containsExactly(0, 1, 2, 3);
        assertThat(YawBehavior.ofParamValue(3)).isEqualTo(YawBehavior.FACE_ALONG_GPS_COURSE);
        assertThatThrownBy(() -> YawBehavior.ofParamValue(4)).hasMessage("WP_YAW_BEHAVIOR must be 0..3, got 4");
    }
}
