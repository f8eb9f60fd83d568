package org.ardusim.vehicle.param;

/**
 * One parameter as the registry declares it: ArduPilot name, default, valid range (inclusive), unit, one-line
 * doc and MAV_PARAM_TYPE. {@code effective} says whether the embedded vehicle acts on it; the others are served
 * so that a ground station's full download looks like SITL's.
 */
public record ParamDef(String name, float defaultValue, float min, float max, String unit, String doc, int type,
                       boolean effective) {
    public ParamDef {
        if (name.isEmpty() || name.length() > 16) {
            throw new IllegalArgumentException("bad parameter name: '" + name + "'");
        }
    }

    /** True when {@code v} is inside the declared range (and not NaN). */
    public boolean accepts(float v) {
        return !Float.isNaN(v) && !Float.isInfinite(v) && v >= min && v <= max;
    }
}
