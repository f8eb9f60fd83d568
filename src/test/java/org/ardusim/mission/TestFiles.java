package org.ardusim.mission;

import java.net.URISyntaxException;
import java.net.URL;
import java.nio.file.Path;

/** Where the test samples and the shipped samples are. */
final class TestFiles {
    /** The shipped samples; Maven runs tests from the project folder. */
    static final Path MISSIONS = Path.of("missions");

    private TestFiles() {
    }

    /** A malformed (or special) sample from src/test/resources/org/ardusim/mission. */
    static Path resource(String name) {
        URL url = TestFiles.class.getResource(name);
        if (url == null) {
            throw new IllegalStateException("test resource missing: " + name);
        }
        try {
            return Path.of(url.toURI());
        } catch (URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }
}
