package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** SYS_STATUS (1): onboard sensors present, enabled and healthy, load, battery and link error counts. */
public record SysStatus(long onboardControlSensorsPresent, long onboardControlSensorsEnabled,
                        long onboardControlSensorsHealth, int load, int voltageBattery, int currentBattery,
                        int batteryRemaining, int dropRateComm, int errorsComm, int errorsCount1,
                        int errorsCount2, int errorsCount3, int errorsCount4,
                        long onboardControlSensorsPresentExtended, long onboardControlSensorsEnabledExtended,
                        long onboardControlSensorsHealthExtended)
        implements MavlinkMessage {
    public static final int ID = 1;
    public static final MessageDef DEF = MessageDef.builder(ID, "SYS_STATUS")
            .u32("onboard_control_sensors_present").u32("onboard_control_sensors_enabled")
            .u32("onboard_control_sensors_health").u16("load").u16("voltage_battery").i16("current_battery")
            .i8("battery_remaining").u16("drop_rate_comm").u16("errors_comm").u16("errors_count1")
            .u16("errors_count2").u16("errors_count3").u16("errors_count4").extensions()
            .u32("onboard_control_sensors_present_extended").u32("onboard_control_sensors_enabled_extended")
            .u32("onboard_control_sensors_health_extended")
            .build(SysStatus::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u32(onboardControlSensorsPresent).u32(onboardControlSensorsEnabled)
                .u32(onboardControlSensorsHealth).u16(load).u16(voltageBattery).i16(currentBattery)
                .u16(dropRateComm).u16(errorsComm).u16(errorsCount1).u16(errorsCount2).u16(errorsCount3)
                .u16(errorsCount4).i8(batteryRemaining).u32(onboardControlSensorsPresentExtended)
                .u32(onboardControlSensorsEnabledExtended).u32(onboardControlSensorsHealthExtended);
    }

    public static SysStatus decode(PayloadReader r) {
        long onboardControlSensorsPresent = r.u32();
        long onboardControlSensorsEnabled = r.u32();
        long onboardControlSensorsHealth = r.u32();
        int load = r.u16();
        int voltageBattery = r.u16();
        int currentBattery = r.i16();
        int dropRateComm = r.u16();
        int errorsComm = r.u16();
        int errorsCount1 = r.u16();
        int errorsCount2 = r.u16();
        int errorsCount3 = r.u16();
        int errorsCount4 = r.u16();
        int batteryRemaining = r.i8();
        long onboardControlSensorsPresentExtended = r.u32();
        long onboardControlSensorsEnabledExtended = r.u32();
        long onboardControlSensorsHealthExtended = r.u32();
        return new SysStatus(onboardControlSensorsPresent, onboardControlSensorsEnabled,
                onboardControlSensorsHealth, load, voltageBattery, currentBattery, batteryRemaining,
                dropRateComm, errorsComm, errorsCount1, errorsCount2, errorsCount3, errorsCount4,
                onboardControlSensorsPresentExtended, onboardControlSensorsEnabledExtended,
                onboardControlSensorsHealthExtended);
    }
}
