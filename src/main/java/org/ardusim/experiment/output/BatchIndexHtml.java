package org.ardusim.experiment.output;

import java.io.BufferedReader;
import java.io.BufferedWriter;
import java.io.IOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.List;

/**
 * A batch's {@code index.html}, beside its {@code index.csv}: the same table (every column of the CSV, one row per
 * run), each run's folder linking to its {@code report.html}. Made from the CSV, whatever its columns, so the two
 * never disagree; rewritten whole (temporary file, then a rename) each time the CSV is.
 */
public final class BatchIndexHtml {
    /** The file name, beside {@code index.csv}. */
    public static final String FILE = "index.html";
    /** The CSV column naming each run's results folder (relative to the index). */
    static final String FOLDER_COLUMN = "folder";
    static final String OUTCOME_COLUMN = "outcome";

    private BatchIndexHtml() {
    }

    /** Writes {@code index.html} beside {@code indexCsv} from its rows; returns the file written. */
    public static Path write(Path indexCsv) throws IOException {
        Path dir = indexCsv.toAbsolutePath().getParent();
        Path out = dir.resolve(FILE);
        Path tmp = dir.resolve(FILE + ".tmp");
        try (BufferedReader in = Files.newBufferedReader(indexCsv, StandardCharsets.UTF_8);
                Writer w = new BufferedWriter(Files.newBufferedWriter(tmp, StandardCharsets.UTF_8))) {
            String title = "ArduSim batch — " + dir.getFileName();
            Html.head(w, title);
            w.write("<h1>" + Html.text(title) + "</h1>\n");
            w.write("<p class=\"sub\">One row per run, as in <a href=\"" + Html.href(indexCsv.getFileName().toString())
                    + "\">" + Html.text(indexCsv.getFileName().toString()) + "</a>; a run's folder opens its"
                    + " report.</p>\n");
            String header = in.readLine();
            List<String> columns = header == null ? List.of() : CsvColumns.split(header);
            int folderAt = columns.indexOf(FOLDER_COLUMN);
            int outcomeAt = columns.indexOf(OUTCOME_COLUMN);
            w.write("<table>\n<thead><tr>");
            for (String c : columns) {
                w.write("<th class=\"l\">" + Html.text(c) + "</th>");
            }
            w.write("</tr></thead>\n<tbody>\n");
            int runs = 0;
            String line;
            while ((line = in.readLine()) != null) {
                if (line.isBlank()) {
                    continue;
                }
                List<String> f = CsvColumns.split(line);
                w.write("<tr>");
                for (int i = 0; i < columns.size(); i++) {
                    String v = i < f.size() ? f.get(i) : "";
                    if (i == folderAt) {
                        w.write("<td class=\"l\">" + folderCell(dir, v) + "</td>");
                    } else if (i == outcomeAt) {
                        w.write("<td class=\"l " + Html.text(v.replaceAll("[^A-Z_]", "")) + "\">" + Html.text(v)
                                + "</td>");
                    } else {
                        w.write("<td class=\"l\">" + Html.text(v) + "</td>");
                    }
                }
                w.write("</tr>\n");
                runs++;
            }
            w.write("</tbody>\n</table>\n<p class=\"sub\">" + runs + (runs == 1 ? " run" : " runs") + ".</p>\n");
            Html.tail(w);
        }
        Files.move(tmp, out, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
        return out;
    }

    /**
     * The run's folder linking to its report (or to the folder, for one written before reports existed): a plain
     * name, or a relative path with {@code /} (a merged index points into its shards' folders).
     */
    private static String folderCell(Path dir, String folder) {
        if (!relativePath(folder)) {
            return Html.text(folder);   // no folder (the run failed before it had one), or not a relative path
        }
        Path report = dir.resolve(folder).resolve(ResultsWriter.REPORT_HTML);
        String target = Files.isRegularFile(report) ? folder + "/" + ResultsWriter.REPORT_HTML : folder + "/";
        return "<a href=\"" + Html.href(target) + "\">" + Html.text(folder) + "</a>";
    }

    private static boolean relativePath(String folder) {
        if (folder.isEmpty() || folder.startsWith("/") || folder.contains("\\") || folder.contains(":")) {
            return false;
        }
        for (String part : folder.split("/", -1)) {
            if (part.isEmpty() || part.equals(".")) {
                return false;
            }
        }
        return true;
    }
}
