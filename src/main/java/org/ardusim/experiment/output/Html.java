package org.ardusim.experiment.output;

import java.io.IOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.util.Locale;

/**
 * What the HTML pages of a results folder share ({@code report.html}, a batch's {@code index.html}): escaping, link
 * encoding, and the page head with its inline style sheet. The pages are HTML5 in its XML-compatible form
 * (well-formed XHTML: every element closed, every attribute quoted), self-contained: no script, no external style
 * sheet, font or image, links only to files beside the page.
 */
final class Html {
    private Html() {
    }

    /**
     * Text for an element's content or a quoted attribute value: {@code & < > " '} escaped, and the characters XML
     * 1.0 forbids (control characters other than tab, newline and carriage return; unpaired surrogates; U+FFFE,
     * U+FFFF) replaced by U+FFFD, so that any string a protocol or a file name holds still gives a well-formed page.
     */
    static String text(String s) {
        if (s == null) {
            return "";
        }
        StringBuilder b = new StringBuilder(s.length() + 16);
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            switch (c) {
                case '&' -> b.append("&amp;");
                case '<' -> b.append("&lt;");
                case '>' -> b.append("&gt;");
                case '"' -> b.append("&quot;");
                case '\'' -> b.append("&#39;");
                default -> {
                    if (Character.isHighSurrogate(c) && i + 1 < s.length() && Character.isLowSurrogate(s.charAt(i + 1))) {
                        b.append(c).append(s.charAt(++i));
                    } else if (Character.isSurrogate(c) || c == 0xFFFE || c == 0xFFFF
                            || (c < 0x20 && c != '\t' && c != '\n' && c != '\r')) {
                        b.append('\uFFFD');
                    } else {
                        b.append(c);
                    }
                }
            }
        }
        return b.toString();
    }

    /**
     * A relative link to a file beside the page ({@code plots/map.png}, {@code 2026-…_mission/report.html}):
     * every byte of its UTF-8 form outside letters, digits and {@code - . _ ~ /} percent-encoded, then escaped for
     * an attribute. A name with a colon can therefore never read as a scheme ({@code http:}).
     */
    static String href(String relativePath) {
        StringBuilder b = new StringBuilder();
        for (byte x : relativePath.getBytes(StandardCharsets.UTF_8)) {
            int c = x & 0xFF;
            if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '.'
                    || c == '_' || c == '~' || c == '/') {
                b.append((char) c);
            } else {
                b.append('%').append(String.format(Locale.ROOT, "%02X", c));
            }
        }
        return text(b.toString());
    }

    /** A number with a fixed number of decimals, or {@code –} when not finite. */
    static String number(double v, int decimals) {
        return Double.isFinite(v) ? String.format(Locale.ROOT, "%." + decimals + "f", v) : "–";
    }

    /** The document up to and including {@code <body>}: doctype, UTF-8, the title, the style sheet. */
    static void head(Writer w, String title) throws IOException {
        w.write("<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\" xml:lang=\"en\">\n<head>\n");
        w.write("<meta charset=\"utf-8\"/>\n");
        w.write("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"/>\n");
        w.write("<meta name=\"generator\" content=\"ArduSim\"/>\n");
        w.write("<title>" + text(title) + "</title>\n");
        w.write("<style>\n" + STYLE + "</style>\n</head>\n<body>\n");
    }

    /** The end of the document. */
    static void tail(Writer w) throws IOException {
        w.write("</body>\n</html>\n");
    }

    private static final String STYLE = """
            body { font-family: system-ui, -apple-system, "Segoe UI", Roboto, Helvetica, Arial, sans-serif;
                   margin: 1.5em auto; max-width: 1120px; padding: 0 1em; color: #23272b; background: #fff; }
            h1 { font-size: 1.5em; margin-bottom: 0.2em; }
            h2 { font-size: 1.15em; margin-top: 1.8em; border-bottom: 1px solid #dde1e6; padding-bottom: 0.2em; }
            .sub { color: #6a737d; margin-top: 0; }
            .outcome { padding: 0.6em 0.9em; border-radius: 6px; font-weight: 600; margin: 1em 0; }
            .COMPLETED, .TIME_LIMIT { background: #e6f4ea; color: #1e6b34; }
            .INTERRUPTED { background: #fff4e0; color: #8a5300; }
            .FAILED { background: #fde8e8; color: #a11a1a; }
            table { border-collapse: collapse; font-size: 0.9em; margin: 0.5em 0; }
            th, td { border: 1px solid #dde1e6; padding: 0.25em 0.6em; text-align: right; }
            th { background: #f3f4f6; }
            td.l, th.l { text-align: left; }
            tr.total td { font-weight: 600; background: #fafbfc; }
            figure { margin: 1.2em 0; }
            figure img { max-width: 100%; height: auto; border: 1px solid #dde1e6; }
            figcaption { color: #4a5259; font-size: 0.9em; margin-top: 0.3em; }
            pre { background: #fafbfc; border: 1px solid #dde1e6; padding: 0.6em; overflow-x: auto; white-space: pre-wrap; }
            .scroll { max-height: 32em; overflow: auto; display: inline-block; }
            .missing { color: #a11a1a; }
            nav a { margin-right: 1em; }
            """;
}
