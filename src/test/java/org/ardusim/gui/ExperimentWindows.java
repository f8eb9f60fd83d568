package org.ardusim.gui;

import java.awt.Window;
import java.util.Optional;

/** The experiment windows a GUI test opened: the one showing, and closing them all after the test. */
final class ExperimentWindows {
    private ExperimentWindows() {
    }

    /** The experiment window on screen, or null. */
    static ExperimentWindow showing() {
        return Edt.call(() -> {
            for (Window x : Window.getWindows()) {
                Optional<ExperimentWindow> e = ExperimentWindow.of(x);
                if (e.isPresent() && x.isShowing()) {
                    return e.get();
                }
            }
            return null;
        });
    }

    /** Exits every experiment window (stopping its run) and disposes every window. */
    static void closeAll() {
        Edt.run(() -> {
            for (Window w : Window.getWindows()) {
                ExperimentWindow.of(w).ifPresent(ExperimentWindow::exit);
            }
        });
        Edt.disposeAll();
    }
}
