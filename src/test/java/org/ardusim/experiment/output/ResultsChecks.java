package org.ardusim.experiment.output;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import javax.xml.parsers.DocumentBuilder;
import javax.xml.parsers.DocumentBuilderFactory;
import org.w3c.dom.Document;
import org.w3c.dom.Element;
import org.w3c.dom.NodeList;

/**
 * Checks of the pictures and pages of a results folder, shared by the unit and end-to-end tests: a PNG decodes,
 * is not tiny and not blank; a page is well-formed XML (a strict parser: the pages are XHTML-compatible HTML5),
 * and every link it has points to a file beside it — no scheme, no host, nothing absolute.
 */
public final class ResultsChecks {
    private ResultsChecks() {
    }

    /** The picture decodes (ImageIO), is at least 400×300 and 5 KB, and is not blank (its pixels vary). */
    public static BufferedImage assertPicture(Path png) throws IOException {
        assertThat(png).isRegularFile();
        assertThat(Files.size(png)).as("size of %s", png.getFileName()).isGreaterThan(5_000);
        BufferedImage img = ImageIO.read(png.toFile());
        assertThat(img).as("%s decodes", png.getFileName()).isNotNull();
        assertThat(img.getWidth()).isGreaterThanOrEqualTo(400);
        assertThat(img.getHeight()).isGreaterThanOrEqualTo(300);
        assertThat(lumaStdDev(img)).as("%s is not blank", png.getFileName()).isGreaterThan(3);
        return img;
    }

    /** Standard deviation of the luma over a grid of about 10 000 pixels. */
    public static double lumaStdDev(BufferedImage img) {
        int stepX = Math.max(1, img.getWidth() / 100);
        int stepY = Math.max(1, img.getHeight() / 100);
        double sum = 0;
        double sq = 0;
        int n = 0;
        for (int y = 0; y < img.getHeight(); y += stepY) {
            for (int x = 0; x < img.getWidth(); x += stepX) {
                int rgb = img.getRGB(x, y);
                double l = 0.299 * ((rgb >> 16) & 0xFF) + 0.587 * ((rgb >> 8) & 0xFF) + 0.114 * (rgb & 0xFF);
                sum += l;
                sq += l * l;
                n++;
            }
        }
        double mean = sum / n;
        return Math.sqrt(Math.max(0, sq / n - mean * mean));
    }

    /** The page parsed by a strict XML parser (namespace-aware, no external entities or DTDs fetched). */
    public static Document parseXhtml(Path page) throws Exception {
        DocumentBuilderFactory f = DocumentBuilderFactory.newInstance();
        f.setNamespaceAware(true);
        f.setFeature("http://apache.org/xml/features/nonvalidating/load-external-dtd", false);
        f.setFeature("http://xml.org/sax/features/external-general-entities", false);
        f.setFeature("http://xml.org/sax/features/external-parameter-entities", false);
        DocumentBuilder b = f.newDocumentBuilder();
        b.setErrorHandler(new org.xml.sax.helpers.DefaultHandler() {
            @Override
            public void error(org.xml.sax.SAXParseException e) throws org.xml.sax.SAXException {
                throw e;
            }
        });
        return b.parse(page.toFile());
    }

    /** The value of every {@code attribute} of every element named {@code element} (any namespace). */
    public static List<String> attributes(Document d, String element, String attribute) {
        NodeList nodes = d.getElementsByTagNameNS("*", element);
        List<String> out = new ArrayList<>();
        for (int i = 0; i < nodes.getLength(); i++) {
            Element e = (Element) nodes.item(i);
            if (e.hasAttribute(attribute)) {
                out.add(e.getAttribute(attribute));
            }
        }
        return out;
    }

    /**
     * No element of the page loads or links anything but files beside it: every {@code href}, {@code src},
     * {@code srcset}, {@code data} or {@code action} is relative (no scheme, no {@code //}, no leading {@code /}) or an
     * in-page anchor; there is no {@code script}, no {@code link} element and no {@code url(} or {@code @import} in
     * its style; returns the relative targets (anchors left out).
     */
    public static List<String> assertOnlyLocalLinks(Document d) {
        assertThat(d.getElementsByTagNameNS("*", "script").getLength()).as("scripts").isZero();
        assertThat(d.getElementsByTagNameNS("*", "link").getLength()).as("link elements").isZero();
        assertThat(d.getElementsByTagNameNS("*", "iframe").getLength()).as("frames").isZero();
        NodeList styles = d.getElementsByTagNameNS("*", "style");
        for (int i = 0; i < styles.getLength(); i++) {
            assertThat(styles.item(i).getTextContent()).doesNotContain("url(").doesNotContain("@import");
        }
        List<String> targets = new ArrayList<>();
        NodeList all = d.getElementsByTagNameNS("*", "*");
        for (int i = 0; i < all.getLength(); i++) {
            Element e = (Element) all.item(i);
            for (String a : new String[] {"href", "src", "srcset", "data", "action", "poster"}) {
                if (!e.hasAttribute(a)) {
                    continue;
                }
                String v = e.getAttribute(a);
                assertThat(v).as("<%s %s>", e.getLocalName(), a).doesNotContainPattern("^[A-Za-z][A-Za-z0-9+.-]*:")
                        .doesNotStartWith("//").doesNotStartWith("/").doesNotContain("\\");
                if (!v.startsWith("#")) {
                    targets.add(java.net.URLDecoder.decode(v, java.nio.charset.StandardCharsets.UTF_8));
                }
            }
            assertThat(e.hasAttribute("style") ? e.getAttribute("style") : "").doesNotContain("url(");
        }
        return targets;
    }

    /** The PNG files in a results folder's {@code plots/}, by name. */
    public static List<String> plotFiles(Path folder) throws IOException {
        try (Stream<Path> s = Files.list(folder.resolve(RunPlots.FOLDER))) {
            return s.map(p -> p.getFileName().toString()).filter(n -> n.endsWith(".png")).sorted().toList();
        }
    }
}
