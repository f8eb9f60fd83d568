package org.ardusim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.slf4j.LoggerFactory;

/** run.log keeps the stack trace of a logged exception (the console shows one line of it). */
class RunLogCaptureTest {
    @Test
    void aLoggedExceptionKeepsItsStackTraceInTheRunLog() {
        RunLogCapture capture = new RunLogCapture();
        capture.attach();
        try {
            LoggerFactory.getLogger("org.ardusim.test").warn("protocol {} failed", "followme",
                    new IllegalStateException("setup failed"));
        } finally {
            capture.detach();
        }
        String log = String.join("\n", capture.lines());
        assertThat(log).contains("WARN org.ardusim.test - protocol followme failed")
                .contains("java.lang.IllegalStateException: setup failed").contains("\tat org.ardusim.experiment");
    }
}
