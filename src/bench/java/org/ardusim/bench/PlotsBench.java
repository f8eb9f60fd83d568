package org.ardusim.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import java.time.Instant;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.TreeMap;
import org.ardusim.experiment.output.Outcome;
import org.ardusim.experiment.output.RadioStatistics;
import org.ardusim.experiment.output.ResultsWriter;
import org.ardusim.experiment.output.RunPlots;
import org.ardusim.experiment.output.RunSummary;

/**
 * The cost of a results folder's pictures on their own: reads a finished results folder the way the GUI's results
 * dialog does ({@link RunPlots.Inputs#read}: config, missions, every path CSV), draws every picture and writes it as
 * PNG into a temporary folder, and prints the seconds of each step and this JVM's peak RSS ({@code VmHWM}). No map
 * tiles (the grid), as on a machine without a tile cache.
 *
 * <pre>
 * mvn -q -o test-compile dependency:build-classpath -Dmdep.outputFile=cp.txt -Dmdep.includeScope=test
 * /usr/bin/time -v java -Djava.awt.headless=true -cp target/classes:target/test-classes:$(cat cp.txt) \
 *     org.ardusim.bench.PlotsBench results/&lt;run&gt;
 * </pre>
 */
public final class PlotsBench {
    private PlotsBench() {
    }

    public static void main(String[] args) throws Exception {
        Path folder = Path.of(args[0]);
        Path out = Files.createTempDirectory("ardusim-plots-bench-");
        long t0 = System.nanoTime();
        RunPlots.Inputs in = RunPlots.Inputs.read(folder, Optional.of(radioOnly(folder)), Optional.empty());
        long t1 = System.nanoTime();
        System.out.printf(Locale.ROOT, "read %d flights: %.2f s, RSS %s%n", in.flights().size(), (t1 - t0) / 1e9,
                rss());
        double drawS = 0;
        for (RunPlots.Plot p : RunPlots.of(in)) {
            long a = System.nanoTime();
            p.draw().get().writePng(out.resolve(p.fileName()), p.widthPx(), p.heightPx());
            double s = (System.nanoTime() - a) / 1e9;
            drawS += s;
            System.out.printf(Locale.ROOT, "  %-22s %6.2f s  %7d B%n", p.fileName(), s,
                    Files.size(out.resolve(p.fileName())));
        }
        System.out.printf(Locale.ROOT, "pictures: %.2f s; peak RSS %s%n",
                drawS, rss());
        try (var s = Files.list(out)) {
            for (Path p : s.toList()) {
                Files.delete(p);
            }
        }
        Files.delete(out);
    }

    /** The radio counters of summary.json (what the radio charts need) in a summary that has nothing else. */
    private static RunSummary radioOnly(Path folder) throws IOException {
        JsonObject j = JsonParser.parseString(Files.readString(folder.resolve(ResultsWriter.SUMMARY)))
                .getAsJsonObject();
        Map<Integer, Map<String, Long>> perUav = new TreeMap<>();
        JsonObject radio = j.getAsJsonObject("radio").getAsJsonObject("perUav");
        for (String uav : radio.keySet()) {
            Map<String, Long> c = new LinkedHashMap<>();
            radio.getAsJsonObject(uav).entrySet().forEach(e -> c.put(e.getKey(), e.getValue().getAsLong()));
            perUav.put(Integer.parseInt(uav), c);
        }
        return new RunSummary(j.get("protocol").getAsString(), Outcome.valueOf(j.get("outcome").getAsString()), "",
                Instant.EPOCH, Instant.EPOCH, 0, 0, List.of(), RadioStatistics.ofPerUav(perUav), List.of(), "");
    }

    private static String rss() throws IOException {
        Path status = Path.of("/proc/self/status");
        if (!Files.isRegularFile(status)) {
            return "unknown";
        }
        return Files.readAllLines(status).stream().filter(l -> l.startsWith("VmHWM")).findFirst()
                .map(l -> l.replaceAll("\\s+", " ").substring(6).trim()).orElse("unknown");
    }
}
