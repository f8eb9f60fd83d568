package org.ardusim.gui;

import java.awt.GraphicsEnvironment;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.extension.BeforeEachCallback;
import org.junit.jupiter.api.extension.ExtensionContext;

/**
 * For tests that open real windows: they need an X display (on CI, {@code xvfb-run -a mvn -B verify}). Without
 * one each test is skipped (and counted as skipped) with a message saying so — except when the environment variable {@code CI} is
 * {@code true}, where a missing display fails the build, so GUI tests never silently stop running there. Also
 * turns map tiles off ({@code ardusim.tiles=off}) so no test ever contacts a tile server, and installs FlatLaf.
 */
public final class RequiresDisplay implements BeforeEachCallback {

    @Override
    public void beforeEach(ExtensionContext context) {
        System.setProperty("ardusim.tiles", "off");
        if (GraphicsEnvironment.isHeadless()) {
            String why = "GUI tests need a display but there is none (DISPLAY=" + System.getenv("DISPLAY")
                    + ", java.awt.headless=" + System.getProperty("java.awt.headless")
                    + "): run them under Xvfb, e.g. xvfb-run -a mvn -B verify";
            if ("true".equalsIgnoreCase(System.getenv("CI"))) {
                throw new IllegalStateException(why + " (failing because CI=true)");
            }
            Assumptions.abort(why);
        }
        ArduSimGui.installLookAndFeel();
    }
}
