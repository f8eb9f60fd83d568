package org.ardusim.cli;

import java.io.PrintStream;

/**
 * A status line on standard error that updates in place on a terminal (carriage return, padded over the longer
 * line before), with lines that stay printed above it. Without a terminal an update prints nothing: the callers
 * then print plain lines of their own, at their pace. Thread-safe.
 */
final class ConsoleLine {
    private final PrintStream out;
    private final boolean tty;
    private int width;

    /** {@code tty}: redraw in place (a terminal); else only kept lines. */
    ConsoleLine(PrintStream out, boolean tty) {
        this.out = out;
        this.tty = tty;
    }

    /** Whether the line is redrawn in place: {@code System.console() != null}, stdin and stdout a terminal. */
    static boolean terminal() {
        return System.console() != null;
    }

    boolean tty() {
        return tty;
    }

    /** Redraws the updating line with {@code line} (on a terminal; elsewhere nothing). */
    synchronized void update(String line) {
        if (tty) {
            draw(line);
            out.flush();
        }
    }

    /** A line that stays; on a terminal it takes the updating line's place (the next update draws below it). */
    synchronized void keep(String line) {
        if (tty) {
            draw(line);
            width = 0;
        } else {
            out.print(line);
        }
        out.print('\n');
        out.flush();
    }

    /** Ends an updating line left on the screen, so that what follows starts a line of its own. */
    synchronized void end() {
        if (tty && width > 0) {
            out.print('\n');
            width = 0;
        }
        out.flush();
    }

    private void draw(String line) {
        String pad = line.length() < width ? " ".repeat(width - line.length()) : "";
        out.print("\r" + line + pad);
        width = line.length();
    }
}
