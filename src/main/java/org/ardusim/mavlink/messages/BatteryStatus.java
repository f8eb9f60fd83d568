package org.ardusim.mavlink.messages;

import java.util.Arrays;
import org.ardusim.mavlink.FieldType;
import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** BATTERY_STATUS (147): one battery's cell voltages (mV), current (cA), consumption, remaining charge and state. */
public record BatteryStatus(int id, int batteryFunction, int type, int temperature, int[] voltages,
                            int currentBattery, int currentConsumed, int energyConsumed, int batteryRemaining,
                            int timeRemaining, int chargeState, int[] voltagesExt, int mode, long faultBitmask)
        implements MavlinkMessage {
    public static final int ID = 147;
    public static final MessageDef DEF = MessageDef.builder(ID, "BATTERY_STATUS")
            .u8("id").u8("battery_function").u8("type").i16("temperature")
            .array("voltages", FieldType.UINT16, 10).i16("current_battery").i32("current_consumed")
            .i32("energy_consumed").i8("battery_remaining").extensions().i32("time_remaining")
            .u8("charge_state").array("voltages_ext", FieldType.UINT16, 4).u8("mode").u32("fault_bitmask")
            .build(BatteryStatus::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.i32(currentConsumed).i32(energyConsumed).i16(temperature).u16s(voltages, 10)
                .i16(currentBattery).u8(id).u8(batteryFunction).u8(type).i8(batteryRemaining).i32(timeRemaining)
                .u8(chargeState).u16s(voltagesExt, 4).u8(mode).u32(faultBitmask);
    }

    public static BatteryStatus decode(PayloadReader r) {
        int currentConsumed = r.i32();
        int energyConsumed = r.i32();
        int temperature = r.i16();
        int[] voltages = r.u16s(10);
        int currentBattery = r.i16();
        int id = r.u8();
        int batteryFunction = r.u8();
        int type = r.u8();
        int batteryRemaining = r.i8();
        int timeRemaining = r.i32();
        int chargeState = r.u8();
        int[] voltagesExt = r.u16s(4);
        int mode = r.u8();
        long faultBitmask = r.u32();
        return new BatteryStatus(id, batteryFunction, type, temperature, voltages, currentBattery,
                currentConsumed, energyConsumed, batteryRemaining, timeRemaining, chargeState, voltagesExt,
                mode, faultBitmask);
    }

    /** Compares the arrays by content (a record's own equals compares array references). */
    @Override
    public boolean equals(Object other) {
        if (this == other) {
            return true;
        }
        if (!(other instanceof BatteryStatus o)) {
            return false;
        }
        return id == o.id && batteryFunction == o.batteryFunction && type == o.type && temperature == o.temperature
                && Arrays.equals(voltages, o.voltages) && currentBattery == o.currentBattery
                && currentConsumed == o.currentConsumed && energyConsumed == o.energyConsumed
                && batteryRemaining == o.batteryRemaining && timeRemaining == o.timeRemaining
                && chargeState == o.chargeState && Arrays.equals(voltagesExt, o.voltagesExt) && mode == o.mode
                && faultBitmask == o.faultBitmask;
    }

    @Override
    public int hashCode() {
        int h = 0;
        h = 31 * h + id;
        h = 31 * h + batteryFunction;
        h = 31 * h + type;
        h = 31 * h + temperature;
        h = 31 * h + Arrays.hashCode(voltages);
        h = 31 * h + currentBattery;
        h = 31 * h + currentConsumed;
        h = 31 * h + energyConsumed;
        h = 31 * h + batteryRemaining;
        h = 31 * h + timeRemaining;
        h = 31 * h + chargeState;
        h = 31 * h + Arrays.hashCode(voltagesExt);
        h = 31 * h + mode;
        h = 31 * h + Long.hashCode(faultBitmask);
        return h;
    }

    @Override
    public String toString() {
        return "BatteryStatus[id=" + id + ", batteryFunction=" + batteryFunction + ", type=" + type
                + ", temperature=" + temperature + ", voltages=" + Arrays.toString(voltages) + ", currentBattery="
                + currentBattery + ", currentConsumed=" + currentConsumed + ", energyConsumed=" + energyConsumed
                + ", batteryRemaining=" + batteryRemaining + ", timeRemaining=" + timeRemaining + ", chargeState="
                + chargeState + ", voltagesExt=" + Arrays.toString(voltagesExt) + ", mode=" + mode
                + ", faultBitmask=" + faultBitmask + "]";
    }
}
