package org.ardusim.protocol.loadtest;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * The reference times of a single UAV, {@code reference.csv}: header {@code mark_m,time_s}, then one line per
 * mark (seconds from the start of the straight flight). Every loadtest run writes one (from its reference run, or
 * from UAV 0 when it flew alone) so that later runs can load it with {@code reference: PATH}.
 */
public final class ReferenceFile {
    private ReferenceFile() {
    }

    public static void write(Path file, double[] marksM, double[] timesS) throws IOException {
        StringBuilder b = new StringBuilder("mark_m,time_s\n");
        for (int k = 0; k < marksM.length; k++) {
            b.append(String.format(Locale.ROOT, "%.1f,%.4f%n", marksM[k], timesS[k]));
        }
        Files.writeString(file, b);
    }

    /** The reference time of each of {@code marksM}; NaN for a mark the file does not have. */
    public static double[] read(Path file, double[] marksM) throws IOException {
        List<String> lines = Files.readAllLines(file);
        if (lines.isEmpty() || !lines.get(0).trim().equals("mark_m,time_s")) {
            throw new IOException(file + ": line 1: expected the header mark_m,time_s");
        }
        List<double[]> rows = new ArrayList<>();
        for (int i = 1; i < lines.size(); i++) {
            String l = lines.get(i).trim();
            if (l.isEmpty()) {
                continue;
            }
            String[] f = l.split(",");
            try {
                rows.add(new double[] {Double.parseDouble(f[0]), Double.parseDouble(f[1])});
            } catch (RuntimeException e) {
                throw new IOException(file + ": line " + (i + 1) + ": expected mark_m,time_s numbers, got '" + l + "'");
            }
        }
        double[] out = new double[marksM.length];
        for (int k = 0; k < marksM.length; k++) {
            out[k] = Double.NaN;
            for (double[] r : rows) {
                if (Math.abs(r[0] - marksM[k]) < 1e-6) {
                    out[k] = r[1];
                }
            }
        }
        return out;
    }
}
