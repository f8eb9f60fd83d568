package org.ardusim.experiment.output;

import java.io.BufferedReader;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * Reads chosen columns of a results CSV file (a header line, then comma-separated rows, as the protocols write
 * them), one row at a time, so a file of any length costs one line of memory. Fields may be quoted CSV-style.
 */
final class CsvColumns {
    /** One row's chosen fields, in the order asked for. */
    interface RowHandler {
        void row(String[] fields);
    }

    private CsvColumns() {
    }

    /**
     * Calls {@code handler} with the fields {@code columns} of every row that has them all; an empty file has no
     * rows. Throws when the header lacks a column (naming the file and the columns).
     */
    static void read(Path file, List<String> columns, RowHandler handler) throws IOException {
        try (BufferedReader in = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            String header = in.readLine();
            if (header == null) {
                return;
            }
            List<String> names = split(header);
            int[] idx = new int[columns.size()];
            int last = 0;
            for (int c = 0; c < idx.length; c++) {
                idx[c] = names.indexOf(columns.get(c));
                if (idx[c] < 0) {
                    throw new IOException(file.getFileName() + " lacks the column '" + columns.get(c) + "' (it has "
                            + String.join(", ", names) + ")");
                }
                last = Math.max(last, idx[c]);
            }
            String line;
            String[] out = new String[idx.length];
            while ((line = in.readLine()) != null) {
                if (line.isBlank()) {
                    continue;
                }
                List<String> f = split(line);
                if (f.size() <= last) {
                    continue;
                }
                for (int c = 0; c < idx.length; c++) {
                    out[c] = f.get(idx[c]);
                }
                handler.row(out);
            }
        }
    }

    /** The fields of one CSV line: commas separate, double quotes quote, {@code ""} is a quote inside quotes. */
    static List<String> split(String line) {
        List<String> out = new ArrayList<>();
        StringBuilder f = new StringBuilder();
        boolean quoted = false;
        for (int i = 0; i < line.length(); i++) {
            char ch = line.charAt(i);
            if (quoted) {
                if (ch == '"' && i + 1 < line.length() && line.charAt(i + 1) == '"') {
                    f.append('"');
                    i++;
                } else if (ch == '"') {
                    quoted = false;
                } else {
                    f.append(ch);
                }
            } else if (ch == '"') {
                quoted = true;
            } else if (ch == ',') {
                out.add(f.toString().trim());
                f.setLength(0);
            } else {
                f.append(ch);
            }
        }
        out.add(f.toString().trim());
        return out;
    }

    /** A number field, {@code NaN} when empty or not a number. */
    static double number(String s) {
        if (s == null || s.isEmpty()) {
            return Double.NaN;
        }
        try {
            return Double.parseDouble(s);
        } catch (NumberFormatException e) {
            return Double.NaN;
        }
    }
}
