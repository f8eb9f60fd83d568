<configuration>
  <!-- Console at INFO on standard error, so standard output stays free for results and progress lines.
       An exception shows on the console as one line (%oneLineEx); its stack trace goes to run.log only.
       The experiment adds a per-run capture (run.log) at run time. -->
  <conversionRule conversionWord="oneLineEx" class="org.ardusim.cli.OneLineThrowable"/>
  <appender name="CONSOLE" class="ch.qos.logback.core.ConsoleAppender">
    <target>System.err</target>
    <encoder>
      <pattern>%d{HH:mm:ss.SSS} %-5level %logger{20} - %msg%oneLineEx%n</pattern>
    </encoder>
  </appender>
  <root level="${ARDUSIM_LOG_LEVEL:-INFO}">
    <appender-ref ref="CONSOLE"/>
  </root>
</configuration>
