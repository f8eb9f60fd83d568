package org.ardusim.mission;

/**
 * A mission file that cannot be used: its message is one line, {@code file:line: what was wrong / expected},
 * fit to show a user as is. Line numbers count from 1; 0 means the file as a whole (e.g. an unknown file type).
 */
public final class MissionFormatException extends Exception {
    private final String file;
    private final int line;
    private final String detail;

    public MissionFormatException(String file, int line, String detail) {
        super(file + (line > 0 ? ":" + line : "") + ": " + detail);
        this.file = file;
        this.line = line;
        this.detail = detail;
    }

    /** The file as the user named it. */
    public String file() {
        return file;
    }

    /** 1-based line number of the problem, 0 when it concerns the whole file. */
    public int line() {
        return line;
    }

    /** What was wrong, without the file and line prefix. */
    public String detail() {
        return detail;
    }
}
