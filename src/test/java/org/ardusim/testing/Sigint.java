package org.ardusim.testing;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

/**
 * Child processes that a test stops with SIGINT (Ctrl-C). A process started in the background by a shell without
 * job control ignores SIGINT, and so does everything it starts — a JVM that starts with SIGINT ignored never runs
 * its shutdown hooks on Ctrl-C. {@link #receivable} makes the child start with SIGINT's default disposition
 * whatever the test JVM inherited ({@code env --default-signal=INT}, coreutils 8.31 and later).
 */
public final class Sigint {
    private static final boolean ENV_CAN_RESET = envCanReset();

    private Sigint() {
    }

    /** {@code command}, started so that SIGINT reaches it with its default disposition. */
    public static List<String> receivable(List<String> command) {
        if (!ENV_CAN_RESET) {
            return command;
        }
        List<String> c = new ArrayList<>(List.of("env", "--default-signal=INT"));
        c.addAll(command);
        return c;
    }

    private static boolean envCanReset() {
        try {
            Process p = new ProcessBuilder("env", "--default-signal=INT", "true").redirectErrorStream(true).start();
            return p.waitFor(10, TimeUnit.SECONDS) && p.exitValue() == 0;
        } catch (java.io.IOException e) {
            return false;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return false;
        }
    }
}
