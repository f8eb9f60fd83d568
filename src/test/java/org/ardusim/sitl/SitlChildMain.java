package org.ardusim.sitl;

import java.nio.file.Path;
import java.util.List;

/** Child JVM for the Ctrl-C test: launches fakes, prints their pids, waits to be interrupted. */
public final class SitlChildMain {
    private SitlChildMain() {
    }

    public static void main(String[] args) throws Exception {
        SitlOptions o = SitlOptions.of(Path.of(args[0]), 2).withBasePort(Integer.parseInt(args[1]))
                .withDefaults(List.of());
        SitlLauncher l = SitlLauncher.start(o);
        StringBuilder sb = new StringBuilder("PIDS");
        for (SitlInstance s : l.instances()) {
            sb.append(' ').append(s.pid());
        }
        System.out.println("ROOT " + l.root());
        System.out.println(sb);
        System.out.flush();
        Thread.sleep(Long.MAX_VALUE); // until SIGINT: the launcher's shutdown hook cleans up
    }
}
