package org.ardusim.experiment.output;

import java.io.BufferedReader;
import java.io.BufferedWriter;
import java.io.Closeable;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * {@code path_<id>.csv}: one UAV's path, a header then one row per {@link PathSample}. Columns (see
 * docs/results.md): {@value #HEADER}. Numbers use a dot and no grouping; latitude and longitude have 7 decimals
 * (about 1 cm), the rest 3; an unknown speed is an empty field. A {@link Writer} appends samples while a run goes
 * on, so paths need not be held in memory; {@link #read(Path)} reads a file back.
 */
public final class PathCsv {
    /** The header line. */
    public static final String HEADER = "time_s,lat_deg,lon_deg,alt_m,x_m,y_m,z_m,speed_mps,heading_deg,mode";

    private PathCsv() {
    }

    /** The file name for a UAV: {@code path_3.csv}. */
    public static String fileName(int uav) {
        return "path_" + uav + ".csv";
    }

    /** One row, without line end. */
    public static String row(PathSample s) {
        return append(new StringBuilder(96), s).toString();
    }

    /** Appends one row, without line end, to {@code b}. */
    public static StringBuilder append(StringBuilder b, PathSample s) {
        Decimal.append(b, s.timeS(), 3).append(',');
        Decimal.append(b, s.latDeg(), 7).append(',');
        Decimal.append(b, s.lonDeg(), 7).append(',');
        Decimal.append(b, s.altM(), 3).append(',');
        Decimal.append(b, s.xM(), 3).append(',');
        Decimal.append(b, s.yM(), 3).append(',');
        Decimal.append(b, s.zM(), 3).append(',');
        if (!Double.isNaN(s.speedMps())) {
            Decimal.append(b, s.speedMps(), 3);
        }
        b.append(',');
        Decimal.append(b, s.headingDeg(), 1).append(',');
        return b.append(field(s.mode()));
    }

    /** Writes a whole path. */
    public static void write(Path file, List<PathSample> path) throws IOException {
        try (Writer w = new Writer(file)) {
            for (PathSample s : path) {
                w.append(s);
            }
        }
    }

    /** Reads a file written by this class; a malformed row throws {@link IOException} naming file and line. */
    public static List<PathSample> read(Path file) throws IOException {
        List<PathSample> out = new ArrayList<>();
        try (BufferedReader r = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            String header = r.readLine();
            if (!HEADER.equals(header)) {
                throw new IOException(file + ": line 1: expected the header " + HEADER);
            }
            String line;
            int n = 1;
            while ((line = r.readLine()) != null) {
                n++;
                if (line.isEmpty()) {
                    continue;
                }
                String[] f = line.split(",", 10);
                try {
                    if (f.length != 10) {
                        throw new NumberFormatException("expected 10 fields, got " + f.length);
                    }
                    String mode = f[9].startsWith("\"") ? f[9].substring(1, f[9].length() - 1).replace("\"\"", "\"")
                            : f[9];
                    out.add(new PathSample(d(f[0]), d(f[1]), d(f[2]), d(f[3]), d(f[4]), d(f[5]), d(f[6]),
                            f[7].isEmpty() ? Double.NaN : d(f[7]), d(f[8]), mode));
                } catch (RuntimeException e) {
                    throw new IOException(file + ": line " + n + ": malformed row (" + e.getMessage() + ")");
                }
            }
        }
        return out;
    }

    /** Appends samples to one UAV's file while the run goes on; {@link #close()} flushes it. */
    public static final class Writer implements Closeable {
        private final BufferedWriter out;

        public Writer(Path file) throws IOException {
            out = Files.newBufferedWriter(file, StandardCharsets.UTF_8);
            out.write(HEADER);
            out.write('\n');
        }

        private final StringBuilder line = new StringBuilder(128);

        public void append(PathSample s) throws IOException {
            line.setLength(0);
            PathCsv.append(line, s).append('\n');
            out.append(line);
        }

        @Override
        public void close() throws IOException {
            out.close();
        }
    }

    private static double d(String s) {
        return Double.parseDouble(s);
    }

    private static String field(String s) {
        if (s.indexOf(',') >= 0 || s.indexOf('"') >= 0 || s.indexOf('\n') >= 0) {
            return '"' + s.replace("\n", " ").replace("\"", "\"\"") + '"';
        }
        return s;
    }
}
