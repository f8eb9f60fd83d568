package org.ardusim.mission;

import java.io.IOException;
import java.math.BigDecimal;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.ardusim.mavlink.MavCmd;
import org.ardusim.mavlink.MavFrame;

/**
 * QGroundControl {@code QGC WPL 110} mission files ({@code .waypoints}): line 1 is the header, then one item a
 * line with 12 tab-separated columns — index, current, frame, command, param1–4, latitude, longitude,
 * altitude, autocontinue. Item 0 is home (a WAYPOINT with the take-off position); then an optional TAKEOFF,
 * WAYPOINT / SPLINE_WAYPOINT items (LOITER_TIME and DO_CHANGE_SPEED are accepted among them), and an optional
 * final LAND or RETURN_TO_LAUNCH. Blank lines are skipped; columns may also be separated by spaces.
 * Stateless; thread-safe.
 */
public final class WaypointsFile {
    /** The only header accepted and the one written. */
    public static final String HEADER = "QGC WPL 110";
    /** File name extension, with the dot. */
    public static final String EXTENSION = ".waypoints";

    private static final String[] COLUMNS = {"index", "current", "frame", "command", "param1", "param2", "param3",
        "param4", "latitude", "longitude", "altitude", "autocontinue"};
    private static final String COMMANDS_ACCEPTED = "WAYPOINT 16, SPLINE_WAYPOINT 82, TAKEOFF 22, LOITER_TIME 19, "
            + "DO_CHANGE_SPEED 178, LAND 21 or RETURN_TO_LAUNCH 20";

    private WaypointsFile() {
    }

    /** Reads one mission; its name is the file name without {@code .waypoints}. */
    public static Mission read(Path file) throws IOException, MissionFormatException {
        String text = Files.readString(file, StandardCharsets.UTF_8);
        return parse(file.toString(), missionName(file), text);
    }

    /** Parses the text of a file; {@code fileName} is used in error messages and, without extension, as name. */
    public static Mission parse(String fileName, String text) throws MissionFormatException {
        return parse(fileName, missionName(Path.of(fileName)), text);
    }

    private static Mission parse(String fileName, String name, String text) throws MissionFormatException {
        String[] lines = text.split("\r\n|\r|\n", -1);
        if (lines.length > 0 && lines[0].startsWith("\uFEFF")) {
            lines[0] = lines[0].substring(1);
        }
        String header = lines.length == 0 ? "" : lines[0].trim();
        if (!header.equals(HEADER)) {
            throw new MissionFormatException(fileName, 1, header.isEmpty()
                    ? "expected the header '" + HEADER + "', got an empty line"
                    : "expected the header '" + HEADER + "', got '" + shorten(header) + "'");
        }
        MissionItem home = null;
        List<MissionItem> items = new ArrayList<>();
        int endLine = 0;
        int lastLine = 1;
        for (int i = 1; i < lines.length; i++) {
            int lineNo = i + 1;
            String line = lines[i].trim();
            if (line.isEmpty()) {
                continue;
            }
            lastLine = lineNo;
            String[] cols = line.split("\\s+");
            if (cols.length != COLUMNS.length) {
                throw new MissionFormatException(fileName, lineNo, "expected " + COLUMNS.length
                        + " tab-separated columns (index, current, frame, command, param1-4, latitude, longitude,"
                        + " altitude, autocontinue), got " + cols.length);
            }
            int index = integer(fileName, lineNo, cols, 0);
            int expectedIndex = home == null ? 0 : items.size() + 1;
            if (index != expectedIndex) {
                throw new MissionFormatException(fileName, lineNo, home == null
                        ? "missing home: expected item 0 (home) as the first item after the header, got item " + index
                        : "expected item index " + expectedIndex + ", got " + index);
            }
            integer(fileName, lineNo, cols, 1);
            int frame = integer(fileName, lineNo, cols, 2);
            int command = integer(fileName, lineNo, cols, 3);
            double p1 = real(fileName, lineNo, cols, 4);
            double p2 = real(fileName, lineNo, cols, 5);
            double p3 = real(fileName, lineNo, cols, 6);
            double p4 = real(fileName, lineNo, cols, 7);
            double lat = real(fileName, lineNo, cols, 8);
            double lon = real(fileName, lineNo, cols, 9);
            double alt = real(fileName, lineNo, cols, 10);
            int autoContinue = integer(fileName, lineNo, cols, 11);
            if (autoContinue != 0 && autoContinue != 1) {
                throw new MissionFormatException(fileName, lineNo, "column 12 (autocontinue): expected 0 or 1, got "
                        + cols[11]);
            }
            MissionItem item = new MissionItem(command, frame, p1, p2, p3, p4, lat, lon, alt, autoContinue == 1);
            if (home == null) {
                home = checkHome(fileName, lineNo, item);
                continue;
            }
            if (endLine != 0) {
                throw new MissionFormatException(fileName, lineNo, "nothing may follow the final "
                        + items.get(items.size() - 1).commandName() + " of line " + endLine
                        + ": expected the end of the file");
            }
            checkItem(fileName, lineNo, item, items.size() + 1);
            if (item.isMissionEnd()) {
                endLine = lineNo;
            }
            items.add(item);
        }
        if (home == null) {
            throw new MissionFormatException(fileName, lastLine + 1,
                    "missing home: expected item 0 (home) after the header");
        }
        if (items.stream().noneMatch(MissionItem::isWaypoint)) {
            throw new MissionFormatException(fileName, lastLine,
                    "empty mission: expected at least one WAYPOINT or SPLINE_WAYPOINT after home");
        }
        return new Mission(name, home, items);
    }

    private static MissionItem checkHome(String file, int line, MissionItem item) throws MissionFormatException {
        if (item.command() != MavCmd.NAV_WAYPOINT) {
            throw new MissionFormatException(file, line, "missing home: item 0 must be the home WAYPOINT (16), got "
                    + MissionItem.commandName(item.command()) + " (" + item.command() + ")");
        }
        checkFrame(file, line, item);
        checkPosition(file, line, item);
        if (item.latDeg() == 0 && item.lonDeg() == 0) {
            throw new MissionFormatException(file, line,
                    "missing home: item 0 is at 0,0; expected the take-off latitude and longitude");
        }
        return item;
    }

    private static void checkItem(String file, int line, MissionItem item, int index) throws MissionFormatException {
        switch (item.command()) {
            case MavCmd.NAV_WAYPOINT, MavCmd.NAV_SPLINE_WAYPOINT, MavCmd.NAV_LOITER_TIME -> {
                checkFrame(file, line, item);
                checkPosition(file, line, item);
                if (item.latDeg() == 0 && item.lonDeg() == 0) {
                    throw new MissionFormatException(file, line, item.commandName()
                            + " at 0,0: expected its latitude and longitude");
                }
            }
            case MavCmd.NAV_TAKEOFF -> {
                if (index != 1) {
                    throw new MissionFormatException(file, line,
                            "TAKEOFF is allowed only as item 1, right after home; found at item " + index);
                }
                checkFrame(file, line, item);
            }
            case MavCmd.NAV_LAND -> {
                checkFrame(file, line, item);
                checkPosition(file, line, item);
            }
            case MavCmd.NAV_RETURN_TO_LAUNCH, MavCmd.DO_CHANGE_SPEED -> {
                // position and frame unused
            }
            default -> throw new MissionFormatException(file, line, "unknown command " + item.command()
                    + ": expected " + COMMANDS_ACCEPTED);
        }
    }

    private static void checkFrame(String file, int line, MissionItem item) throws MissionFormatException {
        switch (item.frame()) {
            case MavFrame.GLOBAL, MavFrame.GLOBAL_RELATIVE_ALT, MavFrame.GLOBAL_INT, MavFrame.GLOBAL_RELATIVE_ALT_INT -> {
            }
            default -> throw new MissionFormatException(file, line, "unsupported frame " + item.frame() + " for "
                    + item.commandName() + ": expected 0 (GLOBAL), 3 (GLOBAL_RELATIVE_ALT), 5 (GLOBAL_INT) or"
                    + " 6 (GLOBAL_RELATIVE_ALT_INT)");
        }
    }

    private static void checkPosition(String file, int line, MissionItem item) throws MissionFormatException {
        if (item.latDeg() < -90 || item.latDeg() > 90) {
            throw new MissionFormatException(file, line, "column 9 (latitude): expected -90..90 degrees, got "
                    + item.latDeg());
        }
        if (item.lonDeg() < -180 || item.lonDeg() > 180) {
            throw new MissionFormatException(file, line, "column 10 (longitude): expected -180..180 degrees, got "
                    + item.lonDeg());
        }
    }

    private static int integer(String file, int line, String[] cols, int col) throws MissionFormatException {
        try {
            return Integer.parseInt(cols[col]);
        } catch (NumberFormatException e) {
            throw new MissionFormatException(file, line, "column " + (col + 1) + " (" + COLUMNS[col]
                    + "): expected an integer, got '" + shorten(cols[col]) + "'");
        }
    }

    private static double real(String file, int line, String[] cols, int col) throws MissionFormatException {
        double v;
        if (col >= 4 && col <= 7 && cols[col].equalsIgnoreCase("nan")) {
            return Double.NaN; // QGC writes an unset param (e.g. yaw) as nan
        }
        try {
            v = Double.parseDouble(cols[col]);
        } catch (NumberFormatException e) {
            v = Double.NaN;
        }
        if (!Double.isFinite(v) || cols[col].endsWith("d") || cols[col].endsWith("f")
                || cols[col].endsWith("D") || cols[col].endsWith("F")) {
            throw new MissionFormatException(file, line, "column " + (col + 1) + " (" + COLUMNS[col]
                    + "): expected a number, got '" + shorten(cols[col]) + "'");
        }
        return v;
    }

    /** The file's text for a vehicle-style list (home first), as {@link #write(Path, List)} writes it. */
    public static String format(List<MissionItem> itemsWithHome) {
        if (itemsWithHome.isEmpty()) {
            throw new IllegalArgumentException("a QGC WPL 110 file needs at least the home item");
        }
        StringBuilder s = new StringBuilder(HEADER).append('\n');
        for (int i = 0; i < itemsWithHome.size(); i++) {
            MissionItem it = itemsWithHome.get(i);
            s.append(i).append('\t').append(i == 0 ? 1 : 0).append('\t').append(it.frame()).append('\t')
                    .append(it.command()).append('\t').append(plain(it.param1())).append('\t')
                    .append(plain(it.param2())).append('\t').append(plain(it.param3())).append('\t')
                    .append(plain(it.param4())).append('\t').append(plain(it.latDeg())).append('\t')
                    .append(plain(it.lonDeg())).append('\t').append(plain(it.altM())).append('\t')
                    .append(it.autoContinue() ? 1 : 0).append('\n');
        }
        return s.toString();
    }

    /** The file's text for a mission (home, then its items). */
    public static String format(Mission mission) {
        return format(mission.withHome());
    }

    /** Writes a mission; reading the file back yields an equal mission. */
    public static void write(Path file, Mission mission) throws IOException {
        write(file, mission.withHome());
    }

    /** Writes a vehicle-style list (home first), e.g. the output of {@link MissionPlanner}. */
    public static void write(Path file, List<MissionItem> itemsWithHome) throws IOException {
        Files.writeString(file, format(itemsWithHome), StandardCharsets.UTF_8);
    }

    /** Shortest decimal text that parses back to the same double, never in exponent notation. */
    static String plain(double v) {
        if (v == 0) {
            return "0";
        }
        if (Double.isNaN(v)) {
            return "nan";
        }
        return BigDecimal.valueOf(v).stripTrailingZeros().toPlainString();
    }

    static String missionName(Path file) {
        Path fileName = file.getFileName();
        String n = fileName == null ? file.toString() : fileName.toString();
        int dot = n.lastIndexOf('.');
        return dot > 0 ? n.substring(0, dot) : n;
    }

    static String shorten(String s) {
        return s.length() <= 40 ? s : s.substring(0, 37) + "...";
    }
}
