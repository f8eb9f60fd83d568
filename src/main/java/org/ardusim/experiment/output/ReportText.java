package org.ardusim.experiment.output;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import org.ardusim.experiment.collision.CollisionEvent;

/**
 * report.txt: the readable report. Its first line always states the outcome ({@code Outcome: COMPLETED —
 * protocol finished}); a run that did not run to its end says so there ({@code Outcome: INTERRUPTED — ... —
 * PARTIAL RESULTS, up to the interruption}).
 */
public final class ReportText {
    private ReportText() {
    }

    public static String format(RunSummary s) {
        StringBuilder r = new StringBuilder();
        r.append("Outcome: ").append(s.outcome()).append(" — ").append(s.outcomeReason());
        if (!s.outcome().ranToItsEnd()) {
            r.append(" — PARTIAL RESULTS, up to the ")
                    .append(s.outcome() == Outcome.FAILED ? "failure" : "interruption");
        }
        r.append('\n');
        r.append("ArduSim experiment report\n\n");
        r.append(String.format(Locale.ROOT, "Protocol:       %s%n", s.protocol()));
        r.append(String.format(Locale.ROOT, "Started:        %s%n", s.startedAt()));
        r.append(String.format(Locale.ROOT, "Ended:          %s%n", s.endedAt()));
        r.append(String.format(Locale.ROOT, "Test duration:  %.1f s%n", s.testDurationS()));
        r.append(String.format(Locale.ROOT, "UAVs:           %d%n", s.uavs().size()));
        r.append(String.format(Locale.ROOT, "Seed:           %d%n", s.seed()));

        r.append("\nPer UAV\n");
        r.append(String.format(Locale.ROOT, "%5s %16s %13s %16s %17s%n", "UAV", "flight time (s)", "distance (m)",
                "max speed (m/s)", "battery used (%)"));
        for (UavResult u : s.uavs()) {
            FlightStatistics f = u.flight();
            r.append(String.format(Locale.ROOT, "%5d %16.1f %13.1f %16.2f %17s%n", u.uav(), f.flightTimeS(),
                    f.distanceM(), f.maxSpeedMps(),
                    Double.isNaN(u.batteryUsedPercent()) ? "-" : String.format(Locale.ROOT, "%.1f",
                            u.batteryUsedPercent())));
        }

        List<UavResult> lost = s.uavs().stream().filter(u -> u.loss().isPresent()).toList();
        if (!lost.isEmpty()) {
            r.append("\nLinks lost: ").append(lost.size()).append('\n');
            for (UavResult u : lost) {
                r.append("  UAV ").append(u.uav()).append(' ').append(u.loss().get().describe()).append('\n');
            }
        }

        r.append("\nCollisions: ").append(s.collisions().size()).append('\n');
        for (CollisionEvent e : s.collisions()) {
            r.append("  ").append(e.describe()).append('\n');
        }

        r.append("\nRadio (frames)\n");
        RadioStatistics radio = s.radio();
        if (radio.total().isEmpty()) {
            r.append("  no radio statistics\n");
        } else {
            Set<String> names = new LinkedHashSet<>(radio.total().keySet());
            radio.perUav().values().forEach(c -> names.addAll(c.keySet()));
            List<String> columns = new ArrayList<>(names);
            StringBuilder header = new StringBuilder(String.format(Locale.ROOT, "%7s", "UAV"));
            List<Integer> widths = new ArrayList<>();
            for (String c : columns) {
                int w = Math.max(c.length(), 8);
                widths.add(w);
                header.append(' ').append(pad(c, w));
            }
            r.append(header).append('\n');
            radio.perUav().forEach((uav, c) -> r.append(row(String.valueOf(uav), c, columns, widths)));
            r.append(row("total", radio.total(), columns, widths));
        }

        r.append("\nProtocol result\n");
        r.append(s.protocolResult().isBlank() ? "  (none)\n" : indent(s.protocolResult()));
        return r.toString();
    }

    private static String row(String label, Map<String, Long> counters, List<String> columns, List<Integer> widths) {
        StringBuilder b = new StringBuilder(String.format(Locale.ROOT, "%7s", label));
        for (int i = 0; i < columns.size(); i++) {
            Long v = counters.get(columns.get(i));
            b.append(' ').append(pad(v == null ? "-" : v.toString(), widths.get(i)));
        }
        return b.append('\n').toString();
    }

    private static String pad(String s, int width) {
        return " ".repeat(Math.max(0, width - s.length())) + s;
    }

    private static String indent(String text) {
        StringBuilder b = new StringBuilder();
        for (String line : text.strip().split("\\R")) {
            b.append("  ").append(line).append('\n');
        }
        return b.toString();
    }
}
