package org.ardusim.mavlink;

/** MAV_PARAM_TYPE values of PARAM_VALUE.param_type and PARAM_SET.param_type. */
public final class MavParamType {
    public static final int UINT8 = 1;
    public static final int INT8 = 2;
    public static final int UINT16 = 3;
    public static final int INT16 = 4;
    public static final int UINT32 = 5;
    public static final int INT32 = 6;
    public static final int UINT64 = 7;
    public static final int INT64 = 8;
    public static final int REAL32 = 9;
    public static final int REAL64 = 10;

    private MavParamType() {
    }
}
