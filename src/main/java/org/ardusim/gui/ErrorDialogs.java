package org.ardusim.gui;

import java.awt.Component;
import javax.swing.JOptionPane;

/**
 * How the GUI reports an expected failure (a bad file, a missing binary, a port in use): a modal dialog with
 * the one-line reason, after which the application carries on. Never a stack trace.
 */
public final class ErrorDialogs {
    private ErrorDialogs() {
    }

    /** Shows {@code reason} (one line; several lines are kept) under {@code title}. Event thread. */
    public static void show(Component parent, String title, String reason) {
        JOptionPane.showMessageDialog(parent, reason, title, JOptionPane.ERROR_MESSAGE);
    }
}
