package org.ardusim.mission;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;
import javax.xml.XMLConstants;
import javax.xml.parsers.ParserConfigurationException;
import javax.xml.parsers.SAXParser;
import javax.xml.parsers.SAXParserFactory;
import org.ardusim.mavlink.MavFrame;
import org.ardusim.mission.geo.GeoPoint;
import org.xml.sax.Attributes;
import org.xml.sax.Locator;
import org.xml.sax.SAXException;
import org.xml.sax.SAXParseException;
import org.xml.sax.helpers.DefaultHandler;

/**
 * Google Earth KML missions: every {@code LineString} in the document is one UAV's mission, in document order,
 * wherever it sits (Document, Folder, Placemark, MultiGeometry; any namespace or none). Its
 * {@code <coordinates>} are whitespace-separated {@code lon,lat[,alt]} tuples: the first is the take-off point
 * (home), every further one a WAYPOINT at {@code alt} metres above home (0 when absent — the minimum altitude of
 * {@link MissionOptions} then applies). The mission is named after its Placemark ({@code name-1},
 * {@code name-2}, ... when a Placemark holds several LineStrings), or {@code <file>-<n>} without a name.
 *
 * <p>{@link #format(List)} writes missions back as KML (for results and Google Earth).
 *
 * <p>Parsed with the JDK's SAX parser, DOCTYPE declarations refused and external entities disabled, so a file
 * cannot make the parser read other files or the network. Stateless; thread-safe.
 */
public final class KmlFile {
    /** File name extension, with the dot. */
    public static final String EXTENSION = ".kml";

    private KmlFile() {
    }

    /** Reads every LineString of a file as one mission each, in document order. */
    public static List<Mission> read(Path file) throws IOException, MissionFormatException {
        return parse(file.toString(), Files.readAllBytes(file));
    }

    /** Parses a document's bytes; {@code fileName} is used in error messages and default names. */
    public static List<Mission> parse(String fileName, byte[] content) throws MissionFormatException {
        Handler handler = new Handler(fileName, WaypointsFile.missionName(Path.of(fileName)));
        try (InputStream in = new ByteArrayInputStream(content)) {
            newParser().parse(in, handler);
        } catch (SAXParseException e) {
            if (e.getException() instanceof MissionFormatException mfe) {
                throw mfe;
            }
            String why = e.getMessage() != null && e.getMessage().contains("DOCTYPE")
                    ? "expected a KML document without DOCTYPE: DTDs and entities are refused for safety"
                    : "expected a well-formed KML (XML) document: " + e.getMessage();
            throw new MissionFormatException(fileName, Math.max(1, e.getLineNumber()), why);
        } catch (SAXException e) {
            if (e.getException() instanceof MissionFormatException mfe) {
                throw mfe;
            }
            throw new MissionFormatException(fileName, Math.max(1, handler.line()),
                    "expected a well-formed KML (XML) document: " + e.getMessage());
        } catch (IOException e) {
            throw new IllegalStateException("reading from memory failed", e);
        }
        return handler.missions();
    }

    /**
     * A KML document with one Placemark per mission (named after it) holding a LineString: the take-off point,
     * then every item with a position, altitudes relative to ground ({@code relativeToGround}). Reading it back
     * gives the same names and positions (items other than waypoints become waypoints).
     */
    public static String format(List<Mission> missions) {
        StringBuilder s = new StringBuilder();
        s.append("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        s.append("<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n  <Document>\n");
        for (Mission m : missions) {
            s.append("    <Placemark>\n      <name>").append(escape(m.name())).append("</name>\n");
            s.append("      <LineString>\n        <altitudeMode>relativeToGround</altitudeMode>\n");
            s.append("        <coordinates>\n");
            for (GeoPoint p : m.path()) {
                s.append("          ").append(WaypointsFile.plain(p.lonDeg())).append(',')
                        .append(WaypointsFile.plain(p.latDeg())).append(',').append(WaypointsFile.plain(p.altM()))
                        .append('\n');
            }
            s.append("        </coordinates>\n      </LineString>\n    </Placemark>\n");
        }
        s.append("  </Document>\n</kml>\n");
        return s.toString();
    }

    /** Writes {@link #format(List)} to a file (UTF-8). */
    public static void write(Path file, List<Mission> missions) throws IOException {
        Files.writeString(file, format(missions), StandardCharsets.UTF_8);
    }

    private static String escape(String text) {
        return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
    }

    private static SAXParser newParser() {
        try {
            SAXParserFactory f = SAXParserFactory.newInstance();
            f.setNamespaceAware(true);
            f.setValidating(false);
            f.setXIncludeAware(false);
            f.setFeature(XMLConstants.FEATURE_SECURE_PROCESSING, true);
            f.setFeature("http://apache.org/xml/features/disallow-doctype-decl", true);
            f.setFeature("http://xml.org/sax/features/external-general-entities", false);
            f.setFeature("http://xml.org/sax/features/external-parameter-entities", false);
            f.setFeature("http://apache.org/xml/features/nonvalidating/load-external-dtd", false);
            SAXParser parser = f.newSAXParser();
            parser.setProperty(XMLConstants.ACCESS_EXTERNAL_DTD, "");
            parser.setProperty(XMLConstants.ACCESS_EXTERNAL_SCHEMA, "");
            return parser;
        } catch (ParserConfigurationException | SAXException e) {
            throw new IllegalStateException("the JDK's XML parser lacks a required security feature", e);
        }
    }

    /** One LineString as found, before its Placemark's name is known. */
    private record RawLine(List<double[]> lonLatAlt, int line) {
    }

    private static final class Handler extends DefaultHandler {
        private final String fileName;
        private final String baseName;
        private final List<Mission> missions = new ArrayList<>();
        private final Deque<String> path = new ArrayDeque<>();
        private Locator locator;
        private int placemarkDepth = -1;
        private String placemarkName;
        private final List<RawLine> placemarkLines = new ArrayList<>();
        private StringBuilder nameText;
        private StringBuilder coordText;
        private int coordLine;
        private boolean lineHasCoordinates;
        private int lineStringLine;
        private int lastLine = 1;

        Handler(String fileName, String baseName) {
            this.fileName = fileName;
            this.baseName = baseName;
        }

        List<Mission> missions() {
            return missions;
        }

        int line() {
            return locator == null ? 0 : locator.getLineNumber();
        }

        @Override
        public void setDocumentLocator(Locator locator) {
            this.locator = locator;
        }

        @Override
        public void startElement(String uri, String localName, String qName, Attributes attributes) {
            String name = local(localName, qName);
            String parent = path.peek();
            path.push(name);
            switch (name) {
                case "Placemark" -> {
                    placemarkDepth = path.size();
                    placemarkName = null;
                    placemarkLines.clear();
                }
                case "name" -> {
                    if ("Placemark".equals(parent) && path.size() == placemarkDepth + 1) {
                        nameText = new StringBuilder();
                    }
                }
                case "LineString" -> {
                    lineHasCoordinates = false;
                    lineStringLine = line();
                }
                case "coordinates" -> {
                    if ("LineString".equals(parent)) {
                        coordText = new StringBuilder();
                        coordLine = line();
                    }
                }
                default -> {
                }
            }
        }

        @Override
        public void characters(char[] ch, int start, int length) {
            if (coordText != null) {
                coordText.append(ch, start, length);
            } else if (nameText != null) {
                nameText.append(ch, start, length);
            }
        }

        @Override
        public void endElement(String uri, String localName, String qName) throws SAXException {
            lastLine = line();
            String name = path.pop();
            switch (name) {
                case "name" -> {
                    if (nameText != null) {
                        placemarkName = nameText.toString().strip();
                        nameText = null;
                    }
                }
                case "coordinates" -> {
                    if (coordText != null) {
                        List<double[]> tuples = tuples(coordText, coordLine);
                        coordText = null;
                        lineHasCoordinates = true;
                        addLine(new RawLine(tuples, coordLine));
                    }
                }
                case "LineString" -> {
                    if (!lineHasCoordinates) {
                        addLine(new RawLine(List.of(), lineStringLine));
                    }
                }
                case "Placemark" -> {
                    if (path.size() + 1 == placemarkDepth) {
                        flushPlacemark();
                        placemarkDepth = -1;
                    }
                }
                default -> {
                }
            }
        }

        @Override
        public void endDocument() throws SAXException {
            if (missions.isEmpty()) {
                fail(lastLine, "no LineString found: expected one LineString (a path) per UAV");
            }
        }

        private void addLine(RawLine raw) throws SAXException {
            if (raw.lonLatAlt().size() < 2) {
                fail(raw.line(), "empty mission: a LineString needs at least 2 coordinates (the take-off point "
                        + "and one waypoint), got " + raw.lonLatAlt().size());
            }
            if (placemarkDepth > 0) {
                placemarkLines.add(raw);
            } else {
                missions.add(toMission(baseName + "-" + (missions.size() + 1), raw));
            }
        }

        private void flushPlacemark() {
            for (int k = 0; k < placemarkLines.size(); k++) {
                String n;
                if (placemarkName == null || placemarkName.isEmpty()) {
                    n = baseName + "-" + (missions.size() + 1);
                } else {
                    n = placemarkLines.size() == 1 ? placemarkName : placemarkName + "-" + (k + 1);
                }
                missions.add(toMission(n, placemarkLines.get(k)));
            }
            placemarkLines.clear();
        }

        private static Mission toMission(String name, RawLine raw) {
            double[] first = raw.lonLatAlt().get(0);
            MissionItem home = MissionItem.home(first[1], first[0], 0);
            List<MissionItem> items = new ArrayList<>();
            for (int i = 1; i < raw.lonLatAlt().size(); i++) {
                double[] t = raw.lonLatAlt().get(i);
                items.add(MissionItem.waypoint(t[1], t[0], t[2]).withFrame(MavFrame.GLOBAL_RELATIVE_ALT));
            }
            return new Mission(name, home, items);
        }

        private List<double[]> tuples(CharSequence text, int firstLine) throws SAXException {
            List<double[]> out = new ArrayList<>();
            int line = firstLine;
            int i = 0;
            int n = text.length();
            while (i < n) {
                char c = text.charAt(i);
                if (c == '\n') {
                    line++;
                    i++;
                    continue;
                }
                if (Character.isWhitespace(c)) {
                    i++;
                    continue;
                }
                int start = i;
                while (i < n && !Character.isWhitespace(text.charAt(i))) {
                    i++;
                }
                out.add(tuple(text.subSequence(start, i).toString(), line));
            }
            return out;
        }

        private double[] tuple(String token, int line) throws SAXException {
            String[] parts = token.split(",", -1);
            if (parts.length < 2 || parts.length > 3) {
                fail(line, "bad coordinate tuple '" + WaypointsFile.shorten(token) + "': expected lon,lat[,alt]");
            }
            double[] v = new double[3];
            for (int k = 0; k < parts.length; k++) {
                try {
                    v[k] = Double.parseDouble(parts[k]);
                } catch (NumberFormatException e) {
                    v[k] = Double.NaN;
                }
                if (!Double.isFinite(v[k]) || parts[k].isEmpty() || Character.isLetter(parts[k].charAt(parts[k].length() - 1))) {
                    fail(line, "bad coordinate tuple '" + WaypointsFile.shorten(token)
                            + "': expected lon,lat[,alt] as numbers");
                }
            }
            if (v[0] < -180 || v[0] > 180 || v[1] < -90 || v[1] > 90) {
                fail(line, "bad coordinate tuple '" + WaypointsFile.shorten(token)
                        + "': expected longitude in -180..180 and latitude in -90..90 (lon,lat order)");
            }
            return v;
        }

        private void fail(int line, String message) throws SAXException {
            throw new SAXException(new MissionFormatException(fileName, Math.max(1, line), message));
        }

        private static String local(String localName, String qName) {
            if (localName != null && !localName.isEmpty()) {
                return localName;
            }
            int colon = qName.indexOf(':');
            return colon >= 0 ? qName.substring(colon + 1) : qName;
        }
    }
}
