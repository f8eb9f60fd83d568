package org.ardusim.copter;

import java.util.Locale;
import java.util.Optional;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mavlink.MavFrame;
import org.ardusim.mission.MissionItem;

/**
 * What ArduCopter (4.7) keeps of a mission item, read from AP_Mission: an uploaded MISSION_ITEM_INT is turned into
 * a packed 15-byte command ({@code mavlink_int_to_mission_cmd}), stored, and turned back on download
 * ({@code mission_cmd_to_mavlink_int}). What survives, per command the project writes:
 *
 * <table>
 * <caption>params ArduCopter keeps (p1..p4) and how; every other param comes back 0</caption>
 * <tr><th>command</th><th>kept</th><th>position</th></tr>
 * <tr><td>WAYPOINT 16, SPLINE_WAYPOINT 82, TAKEOFF 22, DO_SET_HOME 179</td><td>p1 as a 16-bit unsigned integer
 * (hold seconds; pitch; use-current), truncated</td><td>yes</td></tr>
 * <tr><td>LAND 21</td><td>p1 as uint16; p4 comes back -1 when sent negative, else 1</td><td>yes</td></tr>
 * <tr><td>LOITER_UNLIM 17</td><td>p3 (radius, sign = direction) as ±uint16</td><td>yes</td></tr>
 * <tr><td>LOITER_TIME 19</td><td>p1 as uint16; p3 comes back -1 (sent negative) or 1; p4 1 when sent &gt; 0</td>
 * <td>yes</td></tr>
 * <tr><td>LOITER_TURNS 18</td><td>p1 turns in a byte (below 1: in 1/256 steps), p3 radius in a byte (above 255 m:
 * in 10 m steps), sign = direction; p4 1 when sent &gt; 0</td><td>yes</td></tr>
 * <tr><td>RETURN_TO_LAUNCH 20</td><td>nothing</td><td>no</td></tr>
 * <tr><td>DELAY 93</td><td>p1 float seconds; p2..p4 (UTC hour, min, sec) as int8</td><td>no</td></tr>
 * <tr><td>CONDITION_DELAY 112</td><td>p1 float</td><td>no</td></tr>
 * <tr><td>CONDITION_YAW 115</td><td>p1, p2 float; p3 int8; p4 uint8</td><td>no</td></tr>
 * <tr><td>DO_JUMP 177</td><td>p1 uint16 target, p2 int16 repeat count</td><td>no</td></tr>
 * <tr><td>DO_CHANGE_SPEED 178</td><td>p1 uint8 speed type, p2, p3 float</td><td>no</td></tr>
 * <tr><td>DO_SET_MODE 176</td><td colspan="2">refused (MAV_MISSION_UNSUPPORTED): not a mission command in
 * AP_Mission</td></tr>
 * </table>
 *
 * <p>A position is kept as latitude and longitude in 1e-7 degree (exactly as MISSION_ITEM_INT carries them) and the
 * altitude as whole centimetres ({@code (int)(z * 100)}, truncated, in float arithmetic), handed back as metres
 * ({@code cm * 0.01} in float); its frame comes back in the plain form: GLOBAL for MISSION, GLOBAL and GLOBAL_INT,
 * GLOBAL_RELATIVE_ALT for both relative frames, GLOBAL_TERRAIN_ALT for both terrain frames (other frames are
 * refused). A command without a position comes back with frame GLOBAL (0) and zeros. Autocontinue always comes
 * back 1, and the current flag is not kept (a download sets it on items whose command number equals the index of
 * the running navigation command, an ArduPilot quirk: never compare it). Item 0 is not what was sent: AP_Mission
 * writes the vehicle's home there (WAYPOINT, frame GLOBAL, altitude above mean sea level, params 0) when the
 * first item arrives and ignores the uploaded item 0.
 *
 * <p>Conversions from float to integer follow C on x86 (as SITL runs): truncation toward zero, then the low bits
 * of the integer type (so -1 in a uint16 field comes back 65535). Commands outside this table are compared as
 * sent. Stateless; thread-safe.
 */
public final class ArduCopterMissionRules {
    private static final int ALT_MAX_M = 83_000;

    private ArduCopterMissionRules() {
    }

    /**
     * The item as ArduCopter will hand it back after storing {@code sent}; empty when ArduCopter refuses it (an
     * unsupported command or frame, an altitude beyond ±83 km), {@code sent} itself for commands these rules do not
     * cover.
     */
    public static Optional<MissionItem> kept(MissionItem sent) {
        int cmd = sent.command();
        if (cmd == MavCmd.DO_SET_MODE || !paramsAccepted(sent)) {
            return Optional.empty();
        }
        if (!covered(cmd)) {
            return Optional.of(sent);
        }
        double p1 = sent.param1();
        double p2 = sent.param2();
        double p3 = sent.param3();
        double p4 = sent.param4();
        double[] p = switch (cmd) {
            case MavCmd.NAV_LAND -> new double[] {u16(p1), 0, 0, !Double.isNaN(p4) && p4 < 0 ? -1 : 1};
            case MavCmd.NAV_LOITER_UNLIM -> new double[] {0, 0, signed(u16(Math.abs(f(p3))), p3 < 0), 0};
            case MavCmd.NAV_LOITER_TIME -> new double[] {u16(p1), 0, f(p3) < 0 ? -1 : 1, f(p4) > 0 ? 1 : 0};
            case MavCmd.NAV_LOITER_TURNS -> loiterTurns(f(p1), f(p3), f(p4));
            case MavCmd.NAV_RETURN_TO_LAUNCH -> new double[] {0, 0, 0, 0};
            case MavCmd.NAV_DELAY -> new double[] {f(p1), i8(p2), i8(p3), i8(p4)};
            case MavCmd.CONDITION_DELAY -> new double[] {f(p1), 0, 0, 0};
            case MavCmd.CONDITION_YAW -> new double[] {f(p1), f(p2), i8(p3), u8(p4)};
            case MavCmd.DO_JUMP -> new double[] {u16(p1), i16(p2), 0, 0};
            case MavCmd.DO_CHANGE_SPEED -> new double[] {u8(p1), f(p2), f(p3), 0};
            default -> new double[] {u16(p1), 0, 0, 0}; // WAYPOINT, SPLINE_WAYPOINT, TAKEOFF, DO_SET_HOME
        };
        if (!storesLocation(cmd)) {
            return Optional.of(new MissionItem(cmd, MavFrame.GLOBAL, p[0], p[1], p[2], p[3], 0, 0, 0, true));
        }
        int frame = keptFrame(sent.frame());
        if (frame < 0 || Math.abs(sent.altM()) >= ALT_MAX_M || Math.abs(sent.latDeg()) > 90
                || Math.abs(sent.lonDeg()) > 180) {
            return Optional.empty();
        }
        int altCm = (int) ((float) sent.altM() * 100.0f);
        return Optional.of(new MissionItem(cmd, frame, p[0], p[1], p[2], p[3], sent.latE7() / 1e7,
                sent.lonE7() / 1e7, altCm * 0.01f, true));
    }

    /** AP_Mission's sanity check: no infinite param, no NaN except param4 of WAYPOINT, LOITER_UNLIM, LAND, TAKEOFF. */
    private static boolean paramsAccepted(MissionItem it) {
        double[] p = {it.param1(), it.param2(), it.param3(), it.param4()};
        boolean nan4 = switch (it.command()) {
            case MavCmd.NAV_WAYPOINT, MavCmd.NAV_LOITER_UNLIM, MavCmd.NAV_LAND, MavCmd.NAV_TAKEOFF -> true;
            default -> false;
        };
        for (int i = 0; i < 4; i++) {
            float v = (float) p[i];
            if (Float.isInfinite(v) || Float.isNaN(v) && !(i == 3 && nan4)) {
                return false;
            }
        }
        return true;
    }

    /** True for the commands whose position AP_Mission stores (its {@code stored_in_location}). */
    public static boolean storesLocation(int command) {
        return switch (command) {
            case MavCmd.NAV_WAYPOINT, MavCmd.NAV_LOITER_UNLIM, MavCmd.NAV_LOITER_TURNS, MavCmd.NAV_LOITER_TIME,
                    MavCmd.NAV_LAND, MavCmd.NAV_TAKEOFF, MavCmd.NAV_SPLINE_WAYPOINT, MavCmd.DO_SET_HOME -> true;
            default -> false;
        };
    }

    private static boolean covered(int command) {
        return switch (command) {
            case MavCmd.NAV_WAYPOINT, MavCmd.NAV_SPLINE_WAYPOINT, MavCmd.NAV_TAKEOFF, MavCmd.DO_SET_HOME,
                    MavCmd.NAV_LAND, MavCmd.NAV_LOITER_UNLIM, MavCmd.NAV_LOITER_TIME, MavCmd.NAV_LOITER_TURNS,
                    MavCmd.NAV_RETURN_TO_LAUNCH, MavCmd.NAV_DELAY, MavCmd.CONDITION_DELAY, MavCmd.CONDITION_YAW,
                    MavCmd.DO_JUMP, MavCmd.DO_CHANGE_SPEED -> true;
            default -> false;
        };
    }

    /** The frame a stored position comes back in, or -1 when ArduCopter refuses the frame. */
    static int keptFrame(int frame) {
        return switch (frame) {
            case MavFrame.MISSION, MavFrame.GLOBAL, MavFrame.GLOBAL_INT -> MavFrame.GLOBAL;
            case MavFrame.GLOBAL_RELATIVE_ALT, MavFrame.GLOBAL_RELATIVE_ALT_INT -> MavFrame.GLOBAL_RELATIVE_ALT;
            case MavFrame.GLOBAL_TERRAIN_ALT, MavFrame.GLOBAL_TERRAIN_ALT_INT -> MavFrame.GLOBAL_TERRAIN_ALT;
            default -> -1;
        };
    }

    private static double[] loiterTurns(float turns, float radius, float xtrack) {
        boolean fraction = turns > 0 && turns < 1;
        float stored = fraction ? turns * 256.0f : turns;
        int low = (int) Math.min(255f, stored) & 0xFF;
        float absRadius = Math.abs(radius);
        boolean tens = absRadius > 255;
        int high = tens ? (int) Math.min(255f, absRadius * 0.1f) & 0xFF : (int) absRadius & 0xFF;
        float outTurns = fraction ? low / 256.0f : low;
        float outRadius = (radius < 0 ? -high : high) * (tens ? 10 : 1);
        return new double[] {outTurns, 0, outRadius, xtrack > 0 ? 1 : 0};
    }

    /**
     * Null when {@code held} (downloaded) is what the vehicle should hold of {@code sent}; else the first field that
     * is neither as sent (on the MISSION_ITEM_INT wire) nor as ArduCopter keeps it. {@code floatPositions}: the
     * held item came as a float MISSION_ITEM, so its position is compared to float32 precision.
     */
    public static Difference difference(MissionItem sent, MissionItem held, boolean floatPositions) {
        if (sent.command() != held.command()) {
            return new Difference("command", sent.commandName(), null, held.commandName());
        }
        MissionItem k = kept(sent).orElse(null);
        int sentFrame = MissionTransfer.plainFrame(sent.frame());
        int heldFrame = MissionTransfer.plainFrame(held.frame());
        if (heldFrame != sentFrame && (k == null || heldFrame != k.frame())) {
            return new Difference("frame", Integer.toString(sentFrame), k == null ? null : Integer.toString(k.frame()),
                    Integer.toString(heldFrame));
        }
        double[] s = {sent.param1(), sent.param2(), sent.param3(), sent.param4()};
        double[] h = {held.param1(), held.param2(), held.param3(), held.param4()};
        double[] kk = k == null ? null : new double[] {k.param1(), k.param2(), k.param3(), k.param4()};
        for (int i = 0; i < 4; i++) {
            if (!same(f(s[i]), h[i]) && (kk == null || !same(kk[i], h[i]))) {
                return new Difference("param" + (i + 1), num(f(s[i])), kk == null ? null : num(kk[i]), num(h[i]));
            }
        }
        Difference d = position("latitude", sent.latE7(), k == null ? null : k.latE7(), held.latDeg(), floatPositions);
        if (d == null) {
            d = position("longitude", sent.lonE7(), k == null ? null : k.lonE7(), held.lonDeg(), floatPositions);
        }
        if (d != null) {
            return d;
        }
        if (!same(f(sent.altM()), held.altM()) && (k == null || !same(k.altM(), held.altM()))) {
            return new Difference("altitude", num(f(sent.altM())), k == null ? null : num(k.altM()),
                    num(held.altM()));
        }
        if (held.autoContinue() != sent.autoContinue() && (k == null || held.autoContinue() != k.autoContinue())) {
            return new Difference("autocontinue", Boolean.toString(sent.autoContinue()),
                    k == null ? null : Boolean.toString(k.autoContinue()), Boolean.toString(held.autoContinue()));
        }
        return null;
    }

    private static Difference position(String field, int sentE7, Integer keptE7, double heldDeg, boolean asFloat) {
        long heldE7 = Math.round(heldDeg * 1e7);
        long tolerance = asFloat ? (long) Math.ceil(Math.ulp((float) heldDeg) * 1e7) : 0;
        boolean ok = Math.abs(heldE7 - sentE7) <= tolerance || keptE7 != null && Math.abs(heldE7 - keptE7) <= tolerance;
        return ok ? null : new Difference(field, deg(sentE7), keptE7 == null ? null : deg(keptE7), deg(heldE7));
    }

    /**
     * One field the vehicle holds otherwise than sent and otherwise than ArduCopter would keep it.
     *
     * @param field the field's name (param1..param4, frame, latitude, longitude, altitude, autocontinue, command)
     * @param sent  its value as sent
     * @param kept  its value as ArduCopter keeps it, null when ArduCopter would refuse the item
     * @param held  its value on the vehicle
     */
    public record Difference(String field, String sent, String kept, String held) {
        @Override
        public String toString() {
            return field + " sent " + sent + (kept == null ? " (ArduCopter refuses the item)"
                    : kept.equals(sent) ? "" : " (ArduCopter keeps " + kept + ")") + ", vehicle holds " + held;
        }
    }

    // ---- C conversions of a float param -------------------------------------------------------------

    private static float f(double v) {
        return (float) v;
    }

    private static int u16(double v) {
        return (int) (float) v & 0xFFFF;
    }

    private static int i16(double v) {
        return (short) (int) (float) v;
    }

    private static int u8(double v) {
        return (int) (float) v & 0xFF;
    }

    private static int i8(double v) {
        return (byte) (int) (float) v;
    }

    private static double signed(int magnitude, boolean negative) {
        return negative ? -magnitude : magnitude;
    }

    private static boolean same(double a, double b) {
        return a == b || Double.isNaN(a) && Double.isNaN(b);
    }

    private static String num(double v) {
        return v == Math.rint(v) && Math.abs(v) < 1e15 ? Long.toString((long) v) : Float.toString((float) v);
    }

    private static String deg(long e7) {
        return String.format(Locale.ROOT, "%.7f", e7 / 1e7);
    }
}
