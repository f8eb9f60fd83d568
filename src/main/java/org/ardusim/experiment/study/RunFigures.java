package org.ardusim.experiment.study;

import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import java.io.BufferedReader;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The figures of one study run, read from its results folder: outcome, readiness, the process's CPU and memory
 * ({@code resources.csv}, {@code cpu.csv}; threads and sockets left: at the last row, once the run closed
 * everything, against the first, before it started anything), the same of the processes it started (the SITL
 * backend's, one per UAV; NaN in a folder written before {@code resources.csv} had them), the radio totals and
 * the UAVs' flight times ({@code summary.json}) and every lag ({@code lag.csv}, load test only; NaN-free,
 * sorted), and how fast the vehicles' clocks ran against the asked speed-up and how far the experiment clock was
 * paced down to follow them ({@code run.log}; NaN when the log does not say).
 */
record RunFigures(String outcome, double readyS, double cpuMeanPercent, double rssPeakMb, double heapPeakMb,
        int threadsMax, int threadsLeft, int socketsLeft, Map<String, Double> testCpuS, Map<String, Long> radio,
        double flightTimeMeanS, double[] lagsS, Map<Double, double[]> lagByMark, double vehicleClock,
        double pacedLowest, double childCpuMeanPercent, double childRssPeakMb, double totalRssPeakMb) {
    /** The run.log line; runs before 2026-12-24 measured "(from heartbeats)". */
    private static final java.util.regex.Pattern CLOCK =
            java.util.regex.Pattern.compile("vehicle clocks \\(from [a-z_ ]+\\): ([0-9.]+)× mean");
    private static final java.util.regex.Pattern PACED =
            java.util.regex.Pattern.compile("experiment clock paced to the vehicles: lowest ([0-9.]+)×");

    static RunFigures read(Path folder) throws IOException {
        JsonObject summary = JsonParser.parseString(Files.readString(folder.resolve("summary.json"),
                StandardCharsets.UTF_8)).getAsJsonObject();
        String outcome = summary.get("outcome").getAsString();
        Map<String, Long> radio = new LinkedHashMap<>();
        if (summary.has("radio") && summary.getAsJsonObject("radio").has("total")) {
            summary.getAsJsonObject("radio").getAsJsonObject("total").entrySet()
                    .forEach(e -> radio.put(e.getKey(), e.getValue().getAsLong()));
        }
        double flight = 0;
        int flown = 0;
        for (var u : summary.getAsJsonArray("uavs")) {
            JsonObject o = u.getAsJsonObject();
            if (o.has("flightTimeS") && !o.get("flightTimeS").isJsonNull()) {
                flight += o.get("flightTimeS").getAsDouble();
                flown++;
            }
        }
        double readyS = Double.NaN;
        double cpuSum = 0;
        int cpuN = 0;
        double rssPeak = 0;
        double heapPeak = 0;
        int threadsMax = 0;
        int threadsEnd = -1;
        int socketsEnd = -1;
        int threadsFirst = -1;
        int socketsFirst = -1;
        double childCpuSum = 0;
        int childCpuN = 0;
        double childRssPeak = Double.NaN;
        double totalRssPeak = Double.NaN;
        for (String[] r : csv(folder.resolve("resources.csv"))) {
            if (threadsFirst < 0) {
                threadsFirst = Integer.parseInt(r[7]);
                socketsFirst = Integer.parseInt(r[9]);
            }
            String state = r[1];
            if (Double.isNaN(readyS) && !state.equals("STARTING_UAVS") && !state.equals("CONFIGURING")) {
                readyS = Double.parseDouble(r[0]);
            }
            if (state.equals("TEST_IN_PROGRESS") && !r[2].equals("NaN")) {
                cpuSum += Double.parseDouble(r[2]);
                cpuN++;
            }
            rssPeak = Math.max(rssPeak, Double.parseDouble(r[4]));
            heapPeak = Math.max(heapPeak, Double.parseDouble(r[5]));
            threadsMax = Math.max(threadsMax, Integer.parseInt(r[7]));
            if (r.length > 12) {   // the children's columns
                double childRss = Double.parseDouble(r[12]);
                if (state.equals("TEST_IN_PROGRESS") && !r[11].equals("NaN")) {
                    childCpuSum += Double.parseDouble(r[11]);
                    childCpuN++;
                }
                childRssPeak = Double.isNaN(childRssPeak) ? childRss : Math.max(childRssPeak, childRss);
                double total = Double.parseDouble(r[3]) + childRss;
                totalRssPeak = Double.isNaN(totalRssPeak) ? total : Math.max(totalRssPeak, total);
            }
            threadsEnd = Integer.parseInt(r[7]);
            socketsEnd = Integer.parseInt(r[9]);
        }
        Map<String, Double> cpu = new LinkedHashMap<>();
        for (String[] r : csv(folder.resolve("cpu.csv"))) {
            cpu.put(r[0], Double.parseDouble(r[3]));
        }
        List<Double> lags = new ArrayList<>();
        Map<Double, List<Double>> byMark = new LinkedHashMap<>();
        Path lagFile = folder.resolve("lag.csv");
        if (Files.isRegularFile(lagFile)) {
            for (String[] r : csv(lagFile)) {
                double l = Double.parseDouble(r[2]);
                if (Double.isFinite(l)) {
                    lags.add(l);
                    byMark.computeIfAbsent(Double.parseDouble(r[1]), k -> new ArrayList<>()).add(l);
                }
            }
        }
        double clock = Double.NaN;
        double paced = Double.NaN;
        Path log = folder.resolve("run.log");
        if (Files.isRegularFile(log)) {
            for (String line : Files.readAllLines(log, StandardCharsets.UTF_8)) {
                java.util.regex.Matcher m = CLOCK.matcher(line);
                if (m.find()) {
                    clock = Double.parseDouble(m.group(1));
                }
                m = PACED.matcher(line);
                if (m.find()) {
                    paced = Double.parseDouble(m.group(1));
                }
            }
        }
        double[] sorted = lags.stream().mapToDouble(Double::doubleValue).sorted().toArray();
        Map<Double, double[]> marks = new LinkedHashMap<>();
        byMark.forEach((m, v) -> marks.put(m, v.stream().mapToDouble(Double::doubleValue).sorted().toArray()));
        return new RunFigures(outcome, readyS, cpuN == 0 ? Double.NaN : cpuSum / cpuN, rssPeak, heapPeak,
                threadsMax, threadsEnd - threadsFirst, socketsEnd - socketsFirst, cpu, radio,
                flown == 0 ? Double.NaN : flight / flown, sorted, marks, clock, paced,
                childCpuN == 0 ? Double.NaN : childCpuSum / childCpuN, childRssPeak, totalRssPeak);
    }

    /** The q-quantile (0..1) of sorted values, linear between neighbours; NaN when there are none. */
    static double quantile(double[] sorted, double q) {
        if (sorted.length == 0) {
            return Double.NaN;
        }
        double at = q * (sorted.length - 1);
        int lo = (int) Math.floor(at);
        int hi = Math.min(sorted.length - 1, lo + 1);
        return sorted[lo] + (sorted[hi] - sorted[lo]) * (at - lo);
    }

    static double mean(double[] v) {
        return v.length == 0 ? Double.NaN : Arrays.stream(v).sum() / v.length;
    }

    /** Rows of a CSV file without its header (plain commas: the study's files have no quoted fields). */
    static List<String[]> csv(Path f) throws IOException {
        List<String[]> out = new ArrayList<>();
        try (BufferedReader r = Files.newBufferedReader(f, StandardCharsets.UTF_8)) {
            String line = r.readLine();
            while ((line = r.readLine()) != null) {
                if (!line.isEmpty()) {
                    out.add(line.split(","));
                }
            }
        }
        return out;
    }
}
