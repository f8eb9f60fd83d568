package org.ardusim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import ch.qos.logback.classic.Level;
import ch.qos.logback.classic.Logger;
import ch.qos.logback.classic.LoggerContext;
import ch.qos.logback.classic.joran.JoranConfigurator;
import ch.qos.logback.classic.spi.LoggingEvent;
import ch.qos.logback.core.OutputStreamAppender;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;

/** The console's log format (src/main/resources/logback.xml): a logged exception is one line, never a trace. */
class ConsoleLogFormatTest {
    @Test
    void aLoggedExceptionIsOneLineNamingItOnTheConsole() throws Exception {
        LoggerContext context = new LoggerContext();   // the product's configuration, not the tests' logback-test.xml
        JoranConfigurator joran = new JoranConfigurator();
        joran.setContext(context);
        joran.doConfigure(Path.of("src/main/resources/logback.xml").toFile());
        Logger root = context.getLogger(org.slf4j.Logger.ROOT_LOGGER_NAME);
        @SuppressWarnings("unchecked")
        OutputStreamAppender<ch.qos.logback.classic.spi.ILoggingEvent> console =
                (OutputStreamAppender<ch.qos.logback.classic.spi.ILoggingEvent>) root.getAppender("CONSOLE");
        assertThat(console).as("the CONSOLE appender of logback.xml").isNotNull();
        Exception e = new IllegalStateException("setup failed: take-off: FAILED: COMPONENT_ARM_DISARM\nsecond line",
                new RuntimeException("cause"));
        LoggingEvent event = new LoggingEvent(Logger.class.getName(), root, Level.ERROR, "protocol thread {} died", e,
                new Object[] {"uav0-setup"});
        String line = new String(console.getEncoder().encode(event), StandardCharsets.UTF_8);
        assertThat(line.lines()).hasSize(1);
        context.stop();
        assertThat(line).contains("protocol thread uav0-setup died (IllegalStateException: setup failed: take-off: "
                + "FAILED: COMPONENT_ARM_DISARM)").doesNotContain("\tat ").doesNotContain("second line");
    }
}
