package org.ardusim.gui;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.slf4j.MDC;

class LogPaneTest {
    private static final Logger LOG = LoggerFactory.getLogger("org.ardusim.test.LogPaneTest");

    @Test
    void logLinesReachThePaneAndFilterByLevelAndUav() {
        GuiLogAppender appender = GuiLogAppender.attachToRoot();
        ch.qos.logback.classic.Logger logger = (ch.qos.logback.classic.Logger) LOG;
        ch.qos.logback.classic.Level level = logger.getLevel();
        logger.setLevel(ch.qos.logback.classic.Level.TRACE);
        logger.setAdditive(true);
        try {
            LogPane pane = Edt.call(() -> new LogPane(appender));
            LOG.info("UAV 3: mode change to GUIDED failed: requires position");
            LOG.warn("UAV 4: battery low");
            LOG.debug("UAV 3: a detail");
            MDC.put("uav", "7");
            LOG.error("link lost");
            MDC.remove("uav");
            LOG.info("experiment started");
            Edt.run(pane::drain);
            assertThat(Edt.call(pane::shownLines)).extracting(LogEntry::message)
                    .containsSubsequence("UAV 3: mode change to GUIDED failed: requires position", "UAV 4: battery low",
                            "link lost", "experiment started")
                    .doesNotContain("UAV 3: a detail");

            Edt.run(() -> pane.setFilter("WARN", null));
            assertThat(Edt.call(pane::shownLines)).extracting(LogEntry::message)
                    .containsExactly("UAV 4: battery low", "link lost");

            Edt.run(() -> pane.setFilter("TRACE", 3));
            assertThat(Edt.call(pane::shownLines)).extracting(LogEntry::message)
                    .contains("UAV 3: a detail", "UAV 3: mode change to GUIDED failed: requires position")
                    .allMatch(m -> m.startsWith("UAV 3:"));

            Edt.run(() -> pane.setFilter("INFO", 7));
            assertThat(Edt.call(pane::shownLines)).extracting(LogEntry::message).containsExactly("link lost");
        } finally {
            logger.setLevel(level);
            appender.detach();
        }
    }
}
